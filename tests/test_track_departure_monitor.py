import numpy as np
import pytest

from ebnn_drake.config import MonitorConfig, TrackConfig
from ebnn_drake.systems.track_departure_monitor import TrackDepartureMonitor
from ebnn_drake.track import OvalTrack


def departing(state, fraction=0.4, horizon_s=0.5):
    """The monitor's flag for a car in ``state`` on the default oval (half width 1.5 m)."""
    monitor = TrackDepartureMonitor(OvalTrack(TrackConfig()), MonitorConfig(
        departure_fraction=fraction, departure_horizon_s=horizon_s))
    context = monitor.CreateDefaultContext()
    monitor.GetInputPort("estimate").FixValue(context, np.asarray(state, dtype=float))
    return monitor.GetOutputPort("departing").Eval(context)[0]


def car(lateral, heading=0.0, speed=5.0, side_slip_mps=0.0):
    """A state on the bottom straight (y = -R, driving +x), ``lateral`` m left of the line."""
    return [0.0, -6.0 + lateral, heading, 0.0, speed, side_slip_mps, 0.0]


@pytest.mark.parametrize("state, expected", [
    (car(0.0), 0.0),                          # On the line, along it.
    (car(0.5), 0.0),                          # Half a metre off, parallel: 0.5 < 0.6 m.
    (car(0.5, heading=0.1), 1.0),             # Heading out at 0.5 m/s: 0.75 m in 0.5 s.
    (car(0.7, heading=-0.3), 0.0),            # Beyond the limit but turning back.
    (car(-0.5, heading=-0.1), 1.0),           # Either side.
    (car(0.3, side_slip_mps=1.0), 1.0),       # Sliding out sideways: 0.8 m in 0.5 s.
    (car(0.7, speed=0.0), 1.0),               # Standing beyond the limit.
    (np.full(7, np.nan), 0.0),                # No estimate yet: no judgement.
])
def test_it_flags_a_car_whose_predicted_pose_leaves_the_inner_band(state, expected):
    assert departing(state) == expected


def test_the_band_scales_with_the_track_and_the_horizon():
    assert departing(car(0.5, heading=0.1), fraction=0.6) == 0.0  # Limit 0.9 m.
    assert departing(car(0.5, heading=0.1), horizon_s=0.1) == 0.0  # 0.55 m.
