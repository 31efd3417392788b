"""What the paper's two faults do to a reading, as plain array functions: the sensors in
``systems/`` inject them in the loop and the learners' uncertainty check
(``learning/evaluate.py``) applies them to held-out frames."""

import numpy as np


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


def add_bars(image, camera_config, phase):
    """A copy of ``image`` (H, W, 3) with rows ``r`` where ``(r - phase) % period < thickness``
    set to the bar gray (the paper's periodic interference)."""
    c = camera_config
    rows = (np.arange(image.shape[0]) - phase) % c.bar_period_px < c.bar_thickness_px
    out = image.copy()
    out[rows] = c.bar_gray
    return out
