import numpy as np

from ebnn_drake.config import TICK_S, MonitorConfig
from ebnn_drake.systems.gps_innovation_monitor import GpsInnovationMonitor, innovation_m


def fix(k, speed=5.0):
    """The fix of a car driving along +x at ``speed``, tick k (yaw 0)."""
    return np.array([speed * TICK_S * k, 0.0, 0.0, 0.0, speed, 0.0, 0.0])


def suspects(fixes):
    monitor = GpsInnovationMonitor(MonitorConfig(enabled=True))
    context = monitor.CreateDefaultContext()
    out = []
    for k, reading in enumerate(fixes):
        context.SetTime(k * TICK_S)
        monitor.GetInputPort("gps").FixValue(context, reading)
        context.SetDiscreteState(monitor.EvalUniquePeriodicDiscreteUpdate(context).value())
        out.append(monitor.GetOutputPort("suspect").Eval(context)[0])
    return out


def test_a_fix_that_follows_from_the_previous_one_is_not_suspect():
    assert suspects([fix(k) for k in range(5)]) == [0.0] * 5
    turning = fix(1)
    turning[2] = np.pi / 2  # Heading +y: the next fix is predicted 25 cm further along y.
    ahead = turning.copy()
    ahead[1] += 5.0 * TICK_S
    assert innovation_m(ahead, turning) < 1e-12


def test_a_stale_a_lost_or_a_jumped_fix_is_suspect_and_the_stream_recovers():
    stale = [fix(0), fix(1), fix(1), fix(1), fix(4), fix(5)]
    # The repeated fix did not move 25 cm; fix(4) is 75 cm on from the stale one; then clean.
    assert suspects(stale) == [0.0, 0.0, 1.0, 1.0, 1.0, 0.0]
    lost = [fix(0), np.full(7, np.nan), fix(2), fix(3)]
    assert suspects(lost) == [0.0, 1.0, 0.0, 0.0]  # No previous fix after the NaN one.
    jumped = [fix(0), fix(1) + np.r_[0.0, 3.0, np.zeros(5)], fix(2)]
    assert suspects(jumped) == [0.0, 1.0, 1.0]
    # A slow car's stale fix moves less than the limit: not suspect (nor material).
    assert suspects([fix(0, 1.0), fix(0, 1.0)]) == [0.0, 0.0]
