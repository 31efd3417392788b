"""The oval track: centre line, tangent, curvature, arc length, projection, laps.

The oval is a "stadium": the points at distance ``radius`` from the segment
``[(-L/2, 0), (L/2, 0)]``. Laps run counter-clockwise and start (s = 0) in the middle of the
bottom straight at (0, -radius), heading +x. Lateral error is positive to the left of the
direction of travel (towards the inside of the oval).
"""

import numpy as np

from ebnn_drake.config import TrackConfig


def stadium_offset(px, py, half_length):
    """Vector from the nearest point of the oval's core segment to (px, py), componentwise.

    Written with numpy ufuncs only, so the expert's numba-compiled cost uses the same code.
    """
    qx = np.minimum(np.maximum(px, -half_length), half_length)
    return px - qx, py


def track_map(config):
    """An oval's map as a track-reading learner takes it after the fix: [straight_length_m,
    radius_m, width_m], TrackConfig's field order (so ``TrackConfig(*map)`` inverts it)."""
    return np.array([config.straight_length_m, config.radius_m, config.width_m])


class OvalTrack:
    """Geometry of a closed oval; all methods are vectorised over points."""

    def __init__(self, config=None):
        config = config or TrackConfig()
        self.config = config
        self.straight_length = float(config.straight_length_m)
        self.radius = float(config.radius_m)
        self.width = float(config.width_m)
        self.half_width = 0.5 * self.width
        self.half_length = 0.5 * self.straight_length
        self.lap_length = 2 * self.straight_length + 2 * np.pi * self.radius

    def project(self, xy):
        """Projects points (..., 2) to (s, lateral_error, tangent_angle) arrays of shape (...)."""
        xy = np.asarray(xy, dtype=float)
        px, py = xy[..., 0], xy[..., 1]
        dx, dy = stadium_offset(px, py, self.half_length)
        angle = np.arctan2(dy, dx)  # -pi/2 on the bottom straight, pi/2 on the top one.
        lateral = self.radius - np.hypot(dx, dy)
        tangent = angle + 0.5 * np.pi
        L, R, h = self.straight_length, self.radius, self.half_length
        s = np.where(
            px > h, h + R * (angle + 0.5 * np.pi),                               # right turn
            np.where(px < -h, h + np.pi * R + L + R * (np.mod(angle, 2 * np.pi) - 0.5 * np.pi),
                     np.where(dy >= 0, h + np.pi * R + (h - px),                 # top straight
                              np.mod(px, self.lap_length))))                     # bottom straight
        return np.mod(s, self.lap_length), lateral, _wrap(tangent)

    def frenet(self, state):
        """Returns (s, lateral_error, heading_error) of states (..., >=3) [x, y, yaw, ...]."""
        state = np.asarray(state, dtype=float)
        s, lateral, tangent = self.project(state[..., :2])
        return s, lateral, _wrap(state[..., 2] - tangent)

    def point(self, s, lateral=0.0):
        """Centre-line point (..., 2) at arc length s, shifted ``lateral`` to the left."""
        s = np.mod(np.asarray(s, dtype=float), self.lap_length)
        tangent = self.tangent_angle(s)
        L, R, h = self.straight_length, self.radius, self.half_length
        right_end, top_end, left_end = h + np.pi * R, h + np.pi * R + L, h + 2 * np.pi * R + L
        # Centre of the nearest core-segment point, then step radially by (R - lateral).
        cx = np.where(s < h, s, np.where(s < right_end, h, np.where(
            s < top_end, h - (s - right_end), np.where(s < left_end, -h, s - self.lap_length))))
        normal = tangent - 0.5 * np.pi  # Outward normal.
        r = R - np.asarray(lateral, dtype=float)
        return np.stack([cx + r * np.cos(normal), r * np.sin(normal)], axis=-1)

    def tangent_angle(self, s):
        """Direction of travel (rad) of the centre line at arc length s."""
        s = np.mod(np.asarray(s, dtype=float), self.lap_length)
        R, h, L = self.radius, self.half_length, self.straight_length
        right_end, top_end, left_end = h + np.pi * R, h + np.pi * R + L, h + 2 * np.pi * R + L
        angle = np.where(s < h, 0.0, np.where(s < right_end, (s - h) / R, np.where(
            s < top_end, np.pi, np.where(s < left_end, np.pi + (s - top_end) / R, 2 * np.pi))))
        return _wrap(angle)

    def curvature(self, s):
        """Signed curvature (1/m, positive = left turn) at arc length s."""
        s = np.mod(np.asarray(s, dtype=float), self.lap_length)
        R, h, L = self.radius, self.half_length, self.straight_length
        on_turn = ((s >= h) & (s < h + np.pi * R)) | ((s >= h + np.pi * R + L) & (s < h + 2 * np.pi * R + L))
        return np.where(on_turn, 1.0 / R, 0.0)

    def start_state(self, speed=0.0, s=0.0, lateral=0.0, heading=0.0):
        """The 7-vector state at arc length s (0: the start line) on the centre line, heading
        along the track; or ``lateral`` metres to the left of it, turned by ``heading`` rad."""
        x, y = self.point(s)
        yaw = float(self.tangent_angle(s))
        x, y = x - lateral * np.sin(yaw), y + lateral * np.cos(yaw)
        return np.array([x, y, yaw + heading, 0.0, speed, 0.0, 0.0])

    def on_track(self, xy):
        """True where the point lies within the track's width."""
        return np.abs(self.project(xy)[1]) <= self.half_width


def _wrap(angle):
    return np.mod(np.asarray(angle) + np.pi, 2 * np.pi) - np.pi


def unwrap_progress(s, lap_length):
    """Distance travelled (m) since the first sample, from a sequence of arc lengths in [0, lap)
    sampled often enough that the car moves less than half a lap between samples."""
    ds = np.diff(np.asarray(s, dtype=float))
    ds = np.mod(ds + 0.5 * lap_length, lap_length) - 0.5 * lap_length
    return np.concatenate([[0.0], np.cumsum(ds)])


def lap_numbers(s, lap_length):
    """The lap (1-based, as the paper counts laps) of each sample of a sequence of arc lengths
    (see unwrap_progress)."""
    return np.floor(unwrap_progress(s, lap_length) / lap_length) + 1
