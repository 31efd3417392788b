import numpy as np

from ebnn_drake.config import TICK_S, MonitorConfig
from ebnn_drake.systems.gps_innovation_monitor import (
    ROW,
    GpsInnovationMonitor,
    innovations_m,
)


def fix(k, speed=5.0):
    """The fix of a car driving along +x at ``speed``, tick k (yaw 0)."""
    return np.array([speed * TICK_S * k, 0.0, 0.0, 0.0, speed, 0.0, 0.0])


def suspects(fixes, window_s=0.2):
    monitor = GpsInnovationMonitor(MonitorConfig(enabled=True, gps_window_s=window_s))
    context = monitor.CreateDefaultContext()
    out = []
    for k, reading in enumerate(fixes):
        context.SetTime(k * TICK_S)
        monitor.GetInputPort("gps").FixValue(context, reading)
        context.SetDiscreteState(monitor.EvalUniquePeriodicDiscreteUpdate(context).value())
        out.append(monitor.GetOutputPort("suspect").Eval(context)[0])
    return out


def test_fixes_that_follow_from_each_other_are_not_suspect_even_in_a_turn():
    assert suspects([fix(k) for k in range(12)]) == [0.0] * 12
    # A circle of radius 6 m at 5 m/s: dead reckoning by the trapezoid rule over 2 s of fixes
    # stays within millimetres of the arc.
    omega, r = 5.0 / 6.0, 6.0
    arc = [np.array([r * np.sin(omega * t), r * (1 - np.cos(omega * t)), omega * t, 0.0, 5.0,
                     0.0, omega]) for t in TICK_S * np.arange(41)]
    history = np.full((40, ROW), np.nan)
    for f in arc[:-1]:
        _, row = innovations_m(f, history)
        history = np.vstack([history[1:], row])
    distances, _ = innovations_m(arc[-1], history)
    assert len(distances) == 40 and distances.max() < 0.01


def test_a_stale_a_lost_or_a_jumped_fix_is_suspect_until_it_leaves_the_window():
    # The repeated fix did not move 25 cm; later fixes disagree with the stale ones in the
    # 4-tick window until those have left it.
    stale = [fix(0), fix(1), fix(1), fix(1), fix(4), fix(5), fix(6), fix(7), fix(8)]
    assert suspects(stale) == [0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0]
    lost = [fix(0), np.full(7, np.nan), fix(2), fix(3)]
    assert suspects(lost) == [0.0, 1.0, 0.0, 0.0]  # Dead reckoning starts over after it.
    jumped = [fix(0), fix(1) + np.r_[0.0, 3.0, np.zeros(5)], *map(fix, range(2, 7))]
    assert suspects(jumped) == [0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0]
    # A slow car's stale fix moves less than the limit: not suspect (nor material).
    assert suspects([fix(0, 0.5), fix(0, 0.5)]) == [0.0, 0.0]


def test_a_slow_drift_is_suspect_once_it_has_grown_by_the_limit_within_the_window():
    """A 0.2 m/s drift (1 cm per tick) under the 6 cm limit: each step is ordinary, but over
    the 2 s window the fixes part from dead reckoning after 7 ticks."""
    drifting = [fix(k) + np.r_[0.0, 0.01 * max(0, k - 5), np.zeros(5)] for k in range(30)]
    flags = suspects(drifting, window_s=2.0)
    assert flags[:12] == [0.0] * 12 and all(flags[12:])
    # The one-tick check alone (a window of one tick) never sees it.
    assert not any(suspects(drifting, window_s=TICK_S))
