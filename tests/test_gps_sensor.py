import numpy as np
import pytest

from ebnn_drake.config import TICK_S, GpsConfig
from ebnn_drake.faults import GpsFault, tick_rng
from ebnn_drake.systems.gps_sensor import GpsSensor, off_track_position
from ebnn_drake.track import OvalTrack

TRACK = OvalTrack()
STATE = np.array([2.0, -6.1, 0.05, 0.0, 5.0, 0.1, 0.02])


def make(fault=(0, 0), seed=1, noise=True):
    gps = GpsSensor(TRACK, seed=seed, noise=noise)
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


def test_a_freeze_from_the_first_tick_holds_the_first_fix():
    gps, context = make((GpsFault.FREEZE, 1.0))
    context.SetTime(0.0)
    first = gps.GetOutputPort("gps").Eval(context).copy()
    assert np.hypot(*(first[:2] - STATE[:2])) < 0.05  # This tick's fix, not a zero state.
    context.SetDiscreteState(gps.EvalUniquePeriodicDiscreteUpdate(context).value())
    gps.GetInputPort("state").FixValue(context, STATE + 1.0)
    context.SetTime(TICK_S)
    np.testing.assert_array_equal(gps.GetOutputPort("gps").Eval(context), first)


# The gps port at t = 7 * TICK_S of make() / make((GpsFault.JUMP, 1.0)), computed once with the
# code on main at 4f5688c (before the drift and noise faults): new faults must not change the
# draws of the clean path or of the existing faults.
MAIN_CLEAN_TICK_7 = [1.998044530422086, -6.101632969727749, 0.05025412455535307, 0.0,
                     4.993994568297187, 0.10903143997394263, 0.02510698317442139]
MAIN_JUMP_TICK_7 = [-9.403196071653827, 1.1442363153053623, *MAIN_CLEAN_TICK_7[2:]]


@pytest.mark.parametrize("fault, expected", [((0, 0), MAIN_CLEAN_TICK_7),
                                             ((GpsFault.JUMP, 1.0), MAIN_JUMP_TICK_7)])
def test_clean_and_jump_readings_are_those_of_main(fault, expected):
    gps, context = make(fault)
    context.SetTime(7 * TICK_S)
    assert gps.GetOutputPort("gps").Eval(context).tolist() == expected


def test_each_tick_draws_noise_presence_then_jump():
    """The per-tick draw order on main, whatever the fault: 7 normals, the presence uniform,
    3 jump uniforms (a new fault may only draw after them, and only when present)."""
    c = GpsConfig()
    std = np.array([c.position_noise_m, c.position_noise_m, c.yaw_noise_rad, 0.0,
                    c.velocity_noise_mps, c.velocity_noise_mps, c.yaw_rate_noise_radps])
    gps, context = make((GpsFault.JUMP, 0.5))
    for k in range(30):
        rng = tick_rng(1, 0, k * TICK_S)
        expected = STATE + std * rng.standard_normal(7)
        present = rng.random() < 0.5
        jump = off_track_position(TRACK, c, rng.random(3))
        if present:
            expected[:2] = jump
        context.SetTime(k * TICK_S)
        np.testing.assert_array_equal(gps.GetOutputPort("gps").Eval(context), expected)


def drive(gps, context, faults):
    """(gps readings, fault_present) over ticks 0, 1, ... with ``faults[k]`` on tick k, the
    20 Hz update applied after each reading (as the Simulator orders them)."""
    readings, present = [], []
    for k, fault in enumerate(faults):
        context.SetTime(k * TICK_S)
        gps.GetInputPort("fault").FixValue(context, np.array(fault, dtype=float))
        readings.append(gps.GetOutputPort("gps").Eval(context).copy())
        present.append(gps.GetOutputPort("fault_present").Eval(context)[0])
        context.SetDiscreteState(gps.EvalUniquePeriodicDiscreteUpdate(context).value())
    return np.array(readings), np.array(present, dtype=bool)


def test_drift_grows_from_each_onset_in_a_drawn_direction():
    drift = (GpsFault.DRIFT, 1.0)
    faults = [(0, 0)] * 10 + [drift] * 50 + [(0, 0)] * 5 + [drift] * 20
    readings, present = drive(*make(noise=False), faults)
    bias = readings[:, :2] - STATE[:2]
    np.testing.assert_array_equal(present, [f[0] != 0 for f in faults])
    assert not bias[~present].any() and not bias[10].any() and not bias[65].any()
    rate = GpsConfig().drift_rate_mps
    for onset, end in [(10, 60), (65, 85)]:
        np.testing.assert_allclose(np.linalg.norm(bias[onset:end], axis=1),
                                   rate * TICK_S * np.arange(end - onset), atol=1e-12)
    first, second = (bias[k] / np.linalg.norm(bias[k]) for k in (59, 84))
    np.testing.assert_allclose(bias[11:60] / np.linalg.norm(bias[11:60], axis=1)[:, None],
                               np.tile(first, (49, 1)), atol=1e-12)
    assert abs(first @ second) < 0.999  # A new direction per onset.
    again, _ = drive(*make(noise=False), faults)
    other, _ = drive(*make(seed=2, noise=False), faults)
    np.testing.assert_array_equal(again, readings)
    assert not np.allclose(other[59], readings[59])


def test_intermittent_drift_keeps_its_onset_and_leaves_clean_ticks_alone():
    faults = [(0, 0)] * 5 + [(GpsFault.DRIFT, 0.5)] * 100
    readings, present = drive(*make(), faults)
    clean, _ = drive(*make(), [(0, 0)] * len(faults))
    np.testing.assert_array_equal(readings[~present], clean[~present])
    assert 0.35 < present[5:].mean() < 0.65
    bias = np.linalg.norm(readings[:, :2] - clean[:, :2], axis=1)
    ticks = np.flatnonzero(present)
    np.testing.assert_allclose(bias[ticks], GpsConfig().drift_rate_mps * TICK_S * (ticks - 5),
                               atol=1e-9)


def test_noise_has_the_configured_std_and_only_on_faulted_ticks():
    config = GpsConfig()
    faults = [(GpsFault.NOISE, 0.3)] * 1000
    readings, present = drive(*make(), faults)
    clean, _ = drive(*make(), [(0, 0)] * len(faults))
    np.testing.assert_array_equal(readings[~present], clean[~present])
    assert present.mean() == pytest.approx(0.3, abs=0.05)
    error = (readings - clean)[present]
    for i, std in [(0, config.noise_position_std_m), (1, config.noise_position_std_m),
                   (2, config.noise_yaw_std_rad)]:
        assert error[:, i].std() == pytest.approx(std, rel=0.15)
        assert abs(error[:, i].mean()) < 0.2 * std
    assert not error[:, 3:].any()  # Roll and velocities keep the normal GPS noise.


def deviations(gps, context, faults):
    """fault_deviation over ticks 0, 1, ... (as ``drive``, with the state fixed)."""
    out = []
    for k, fault in enumerate(faults):
        context.SetTime(k * TICK_S)
        gps.GetInputPort("fault").FixValue(context, np.array(fault, dtype=float))
        out.append(gps.GetOutputPort("fault_deviation").Eval(context)[0])
        context.SetDiscreteState(gps.EvalUniquePeriodicDiscreteUpdate(context).value())
    return np.array(out)


def test_fault_deviation_is_the_error_in_units_of_the_healthy_noise():
    c = GpsConfig()
    # A drift: zero at the onset, then rate * t over the position noise; 0 on clean ticks.
    drift = deviations(*make(noise=False), [(0, 0)] * 3 + [(GpsFault.DRIFT, 1.0)] * 20)
    assert not drift[:4].any()
    np.testing.assert_allclose(drift[3:], c.drift_rate_mps * TICK_S * np.arange(20)
                               / c.position_noise_m, rtol=1e-9)
    # A stale fix of a car that stands still equals the truth: not material.
    assert not deviations(*make(noise=False), [(0, 0)] + [(GpsFault.FREEZE, 1.0)] * 10).any()
    assert np.all(deviations(*make(), [(GpsFault.DROPOUT, 1.0)] * 3) == np.inf)
    assert np.all(deviations(*make(), [(GpsFault.JUMP, 1.0)] * 20)
                  > c.jump_min_offset_m / c.position_noise_m)
