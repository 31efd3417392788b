import numpy as np

from ebnn_drake.config import TICK_S, MonitorConfig
from ebnn_drake.dynamics import vehicle_params, vehicle_step
from ebnn_drake.systems.gps_innovation_monitor import (
    ROW,
    SUBSTEPS,
    GpsInnovationMonitor,
    innovations_m,
)

CONTROL = np.array([0.1, 0.05])  # A gentle left turn at about 5 m/s.


def fixes(n, speed=5.0):
    """The noise-free fixes of the model car driving under CONTROL for n ticks."""
    x = np.array([[0.0, 0.0, 0.0, 0.0, speed, 0.0, 0.0]])
    out = []
    for _ in range(n):
        out.append(x[0].copy())
        x = vehicle_step(x, CONTROL[None], vehicle_params(), TICK_S, SUBSTEPS)
    return out


def shifted(fix, dy):
    return fix + np.r_[0.0, dy, np.zeros(5)]


def suspects(readings, window_s=0.2, **config):
    """The monitor's flags, with the reckoning anchor on unless ``config`` says otherwise."""
    config = {"gps_reckoning_max_s": 20.0, **config}
    monitor = GpsInnovationMonitor(MonitorConfig(enabled=True, gps_window_s=window_s, **config))
    context = monitor.CreateDefaultContext()
    monitor.GetInputPort("control").FixValue(context, CONTROL)
    out = []
    for k, reading in enumerate(readings):
        context.SetTime(k * TICK_S)
        monitor.GetInputPort("gps").FixValue(context, reading)
        context.SetDiscreteState(monitor.EvalUniquePeriodicDiscreteUpdate(context).value())
        out.append(monitor.GetOutputPort("suspect").Eval(context)[0])
    return out


def test_fixes_that_follow_from_each_other_are_not_suspect_even_in_a_turn():
    assert suspects(fixes(60), window_s=2.0) == [0.0] * 60
    # A circle of radius 6 m at 5 m/s: dead reckoning by the trapezoid rule over 2 s of fixes
    # stays within millimetres of the arc.
    omega, r = 5.0 / 6.0, 6.0
    arc = [np.array([r * np.sin(omega * t), r * (1 - np.cos(omega * t)), omega * t, 0.0, 5.0,
                     0.0, omega]) for t in TICK_S * np.arange(41)]
    history = np.full((40, ROW), np.nan)
    for f in arc[:-1]:
        _, _, row = innovations_m(f, history)
        history = np.vstack([history[1:], np.r_[row, 1.0]])
    distances, passed, _ = innovations_m(arc[-1], history)
    assert len(distances) == 40 and distances.max() < 0.01 and passed.all()


def test_a_stale_a_lost_or_a_jumped_fix_is_suspect_and_the_stream_is_trusted_once_it_returns():
    clean = fixes(10)
    # The repeated fix did not move 25 cm; the first fresh fix agrees with the car's motion
    # from the last passed one, so it is passed at once (not held until the stale ones have
    # left the 4-tick window).
    stale = clean[:2] + [clean[1]] * 3 + clean[5:]
    assert suspects(stale) == [0.0, 0.0, 1.0, 1.0, 1.0] + [0.0] * 5
    lost = clean[:2] + [np.full(7, np.nan)] + clean[3:6]
    assert suspects(lost) == [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    jumped = clean[:2] + [shifted(f, 3.0) for f in clean[2:5]] + clean[5:]
    assert suspects(jumped) == [0.0, 0.0, 1.0, 1.0, 1.0] + [0.0] * 5
    # A fix whose position is right but whose yaw is off by 0.1 rad: it does not follow from
    # the car's motion (and must not carry a wrong heading forward).
    turned = clean[:2] + [clean[2] + np.r_[0.0, 0.0, 0.1, np.zeros(4)]] + clean[3:]
    assert suspects(turned) == [0.0, 0.0, 1.0] + [0.0] * 7
    # A slow car's stale fix moves less than the limit: not suspect (nor material).
    slow = fixes(2, speed=0.5)
    assert suspects([slow[0], slow[0]]) == [0.0, 0.0]


def test_a_slow_drift_is_suspect_once_it_has_grown_by_the_limit_and_while_it_grows():
    """A 0.2 m/s drift (1 cm per tick) under the 6 cm limit: each step is ordinary, but over
    the 2 s window the fixes part from dead reckoning after 7 ticks; it stays suspect after
    the passed fixes have left the window (the car's motion since the last passed fix keeps
    it), and the fixes are passed again as soon as the drift is gone."""
    clean = fixes(100)
    drifting = [shifted(f, 0.01 * min(max(0, k - 5), 80)) for k, f in enumerate(clean)]
    drifting[86:] = clean[86:]
    flags = suspects(drifting, window_s=2.0)
    assert flags[:12] == [0.0] * 12 and all(flags[12:86]) and flags[86:] == [0.0] * 14
    # The one-tick check alone (a window of one tick) never sees it.
    assert not any(suspects(drifting[:40], window_s=TICK_S))


def test_without_a_passed_fix_for_longer_than_the_reckoning_limit_the_window_alone_decides():
    """A fix jumped for good: the car's motion keeps it suspect; were the reckoning limit
    shorter than the jump, the self-consistent jumped fixes would be passed once the window
    holds no others (the rule before the reckoning), which is why the limit is long."""
    clean = fixes(30)
    jumped = clean[:2] + [shifted(f, 3.0) for f in clean[2:]]
    assert all(suspects(jumped)[2:])
    fallback = suspects(jumped, gps_reckoning_max_s=0.1)
    assert all(fallback[2:5]) and not any(fallback[7:])


def test_no_reckoning_is_the_window_alone():
    """gps_reckoning_max_s 0 (the default): every fix is checked against every fix of the
    window: after a fault the stream stays suspect until the corrupted fixes have left it."""
    assert MonitorConfig().gps_reckoning_max_s == 0.0
    clean = fixes(10)
    stale = clean[:2] + [clean[1]] * 3 + clean[5:]
    assert suspects(stale, gps_reckoning_max_s=0.0) == [0.0, 0.0] + [1.0] * 7 + [0.0]


def test_the_speed_is_the_last_passed_fix_carried_through_the_controls():
    monitor = GpsInnovationMonitor(MonitorConfig(enabled=True))
    context = monitor.CreateDefaultContext()
    assert np.isnan(monitor.GetOutputPort("speed").Eval(context)[0])  # No fix yet.
    braking = np.array([0.0, -1.0])
    monitor.GetInputPort("control").FixValue(context, braking)
    clean = fixes(2)
    for k, reading in enumerate([clean[0]] + [np.full(7, np.nan)] * 20):
        context.SetTime(k * TICK_S)
        monitor.GetInputPort("gps").FixValue(context, reading)
        context.SetDiscreteState(monitor.EvalUniquePeriodicDiscreteUpdate(context).value())
        if k == 0:
            assert monitor.GetOutputPort("speed").Eval(context)[0] == 5.0
    # One second of full braking from 5 m/s without a fix: the model has the car standing.
    assert monitor.GetOutputPort("speed").Eval(context)[0] < 0.5
