import numpy as np
import pytest

from ebnn_drake.config import TICK_S, GpsConfig
from ebnn_drake.faults import GpsFault
from ebnn_drake.systems.gps_sensor import GpsSensor
from ebnn_drake.track import OvalTrack

TRACK = OvalTrack()
STATE = np.array([2.0, -6.1, 0.05, 0.0, 5.0, 0.1, 0.02])


def make(fault=(0, 0), seed=1):
    gps = GpsSensor(TRACK, seed=seed)
    context = gps.CreateDefaultContext()
    gps.GetInputPort("state").FixValue(context, STATE)
    gps.GetInputPort("fault").FixValue(context, np.array(fault, dtype=float))
    return gps, context


def readings(gps, context, ticks=400):
    out = []
    for k in range(ticks):
        context.SetTime(k * TICK_S)
        out.append(gps.GetOutputPort("gps").Eval(context).copy())
    return np.array(out)


def test_clean_gps_error_is_small_and_seeded():
    gps, context = make()
    error = readings(gps, context) - STATE
    sigma = GpsConfig().position_noise_m
    assert np.abs(error[:, :2]).max() < 6 * sigma
    assert 0.8 * sigma < error[:, 0].std() < 1.2 * sigma
    assert gps.GetOutputPort("fault_present").Eval(context)[0] == 0.0
    np.testing.assert_array_equal(readings(*make()), readings(gps, context))
    assert not np.array_equal(readings(*make(seed=2)), readings(gps, context))


def test_reading_is_the_same_within_a_tick():
    gps, context = make()
    context.SetTime(3 * TICK_S)
    first = gps.GetOutputPort("gps").Eval(context).copy()
    context.SetTime(3 * TICK_S + 1e-12)  # Floating-point round-off in the tick time.
    np.testing.assert_array_equal(gps.GetOutputPort("gps").Eval(context), first)


@pytest.mark.parametrize("probability", [0.3, 1.0])
def test_jump_puts_position_off_the_track_at_rate_p(probability):
    gps, context = make((GpsFault.JUMP, probability))
    values = readings(gps, context, 600)
    off_track = ~TRACK.on_track(values[:, :2])
    assert off_track.mean() == pytest.approx(probability, abs=0.06)
    assert np.abs(values[off_track][:, 2:] - STATE[2:]).max() < 0.1  # Only the position jumps.
    # Jumps land both inside and outside the oval.
    lateral = TRACK.project(values[off_track][:, :2])[1]
    assert (lateral > 0).any() and (lateral < 0).any()


def test_dropout_outputs_nan():
    gps, context = make((GpsFault.DROPOUT, 1.0))
    assert np.isnan(readings(gps, context, 5)).all()


def test_freeze_holds_the_last_good_fix():
    gps, context = make()
    context.SetTime(0.0)
    gps.GetInputPort("state").FixValue(context, STATE)
    before = gps.GetOutputPort("gps").Eval(context).copy()
    # The 20 Hz update stores the fix; then the fault freezes it while the car moves on.
    context.SetDiscreteState(gps.EvalUniquePeriodicDiscreteUpdate(context).value())
    gps.GetInputPort("fault").FixValue(context, [GpsFault.FREEZE, 1.0])
    gps.GetInputPort("state").FixValue(context, STATE + 1.0)
    context.SetTime(TICK_S)
    np.testing.assert_array_equal(gps.GetOutputPort("gps").Eval(context), before)
    assert gps.GetOutputPort("fault_present").Eval(context)[0] == 1.0
