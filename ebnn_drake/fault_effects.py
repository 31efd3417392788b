"""What the faults do to a reading, as plain array functions: the sensors in ``systems/``
inject them in the loop and the learners' uncertainty checks (``learning/evaluate.py``) apply
them to held-out frames."""

import cv2
import numpy as np

from ebnn_drake.faults import CameraFault


def off_track_position(track, gps_config, u):
    """The (x, y) of a GPS jump from 3 uniforms u in [0, 1): anywhere along the lap, beyond
    the outer edge or (where the oval leaves room) the inner one by ``jump_min_offset_m`` to
    ``jump_max_offset_m``."""
    c = gps_config
    inside_room = min(c.jump_max_offset_m, track.radius - track.half_width - 0.25)
    inside = u[0] < 0.5 and inside_room > c.jump_min_offset_m
    top = inside_room if inside else c.jump_max_offset_m
    offset = track.half_width + c.jump_min_offset_m + u[1] * (top - c.jump_min_offset_m)
    return track.point(u[2] * track.lap_length, offset if inside else -offset)


def gps_noise(fix, gps_config, normal):
    """A copy of the GPS ``fix`` with the NOISE fault's white noise on position and yaw, from
    3 standard normals ``normal``."""
    c = gps_config
    out = np.array(fix, dtype=float)
    out[:3] += np.array([c.noise_position_std_m, c.noise_position_std_m,
                         c.noise_yaw_std_rad]) * normal
    return out


def add_bars(image, camera_config, phase):
    """A copy of ``image`` (H, W, 3) with rows ``r`` where ``(r - phase) % period < thickness``
    set to the bar gray (the paper's periodic interference)."""
    c = camera_config
    rows = (np.arange(image.shape[0]) - phase) % c.bar_period_px < c.bar_thickness_px
    out = image.copy()
    out[rows] = c.bar_gray
    return out


def blur(image, camera_config):
    """``image`` box-blurred with a ``blur_kernel_px`` square kernel (defocus, a dirty lens)."""
    k = camera_config.blur_kernel_px
    return cv2.blur(image, (k, k))


def overexpose(image, camera_config):
    """``image`` times ``overexposure_gain``, clipped at 255 (a saturated sensor)."""
    return np.clip(image * camera_config.overexposure_gain, 0, 255).astype(np.uint8)


def add_noise(image, camera_config, rng):
    """``image`` plus Gaussian noise of std ``noise_std`` levels drawn from ``rng``, clipped."""
    noisy = image + rng.normal(0.0, camera_config.noise_std, image.shape)
    return np.clip(np.rint(noisy), 0, 255).astype(np.uint8)


# The stateless camera faults: (image, config, this tick's rng) -> image. FROZEN needs
# the sensor's state (CameraImage).
CAMERA_EFFECTS = {
    CameraFault.BARS: lambda image, c, rng: add_bars(image, c, rng.integers(c.bar_period_px)),
    CameraFault.BLACKOUT: lambda image, c, rng: np.zeros_like(image),
    CameraFault.BLUR: lambda image, c, rng: blur(image, c),
    CameraFault.OVEREXPOSURE: lambda image, c, rng: overexpose(image, c),
    CameraFault.NOISE: add_noise,
}
