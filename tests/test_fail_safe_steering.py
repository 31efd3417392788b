"""FailSafeSteering passes the selector's control through, and while the fail-safe stop is
engaged steers along the track from the state dead-reckoned from the last trusted fix."""

import numpy as np
import pytest

from ebnn_drake.config import TICK_S, Config
from ebnn_drake.dynamics import vehicle_params, vehicle_step
from ebnn_drake.systems.fail_safe_steering import SUBSTEPS, FailSafeSteering
from ebnn_drake.systems.min_variance_selector import FAIL_SAFE, MinVarianceSelector
from ebnn_drake.track import OvalTrack

CONFIG = Config()
TRACK = OvalTrack(CONFIG.track)
IN_THE_TURN = TRACK.start_state(5.0, CONFIG.track.straight_length_m + 3.0)


def make():
    system = FailSafeSteering(TRACK, CONFIG.vehicle)
    return system, system.CreateDefaultContext()


def tick(system, context, control, selected, fix, trusted):
    """Sets the inputs as they read at a tick, runs its update; returns the output after it."""
    for name, value in (("control", control), ("selected", [selected]), ("gps", fix),
                        ("gps_trusted", [float(trusted)])):
        system.GetInputPort(name).FixValue(context, np.asarray(value, dtype=float))
    context.get_mutable_discrete_state().SetFrom(system.EvalUniquePeriodicDiscreteUpdate(context))
    return system.GetOutputPort("control").Eval(context).copy()


def test_while_a_learner_drives_the_control_passes_through():
    system, context = make()
    for _ in range(3):
        assert tick(system, context, [0.3, 0.4], 0, IN_THE_TURN, True).tolist() == [0.3, 0.4]


def test_without_a_trusted_fix_it_holds_the_selectors_steering():
    system, context = make()
    tick(system, context, [0.3, 0.4], 1, IN_THE_TURN, False)  # A camera drives, GPS suspect.
    assert tick(system, context, [0.3, -0.5], FAIL_SAFE, IN_THE_TURN, False).tolist() == [0.3, -0.5]


def test_it_dead_reckons_from_the_last_trusted_fix_through_the_applied_controls():
    system, context = make()
    tick(system, context, [0.3, 0.4], 0, IN_THE_TURN, True)
    # The next tick's inputs: the flag and control still show the last tick; the fix is lost.
    tick(system, context, [0.3, 0.4], 0, np.full(7, np.nan), True)
    p = vehicle_params(CONFIG.vehicle)
    expected = vehicle_step(IN_THE_TURN[None], np.array([[0.3, 0.4]]), p, TICK_S, SUBSTEPS)[0]
    estimate = context.get_discrete_state().get_value()[:7]
    np.testing.assert_allclose(estimate, expected)
    # Engaged (the selector's brake, its held steering): the control applied is Stanley's
    # steering on the estimate with the brake.
    out = tick(system, context, [0.3, -0.5], FAIL_SAFE, np.full(7, np.nan), False)
    applied = np.array([[system.steering(expected), -0.5]])
    expected = vehicle_step(expected[None], applied, p, TICK_S, SUBSTEPS)[0]
    estimate = context.get_discrete_state().get_value()[:7]
    np.testing.assert_allclose(estimate, expected)
    assert out.tolist() == [pytest.approx(system.steering(estimate)), -0.5]


def test_from_the_estimate_it_steers_where_the_gps_monitor_knows_the_car():
    """With the monitors (from_estimate): no state of its own, no trusted fix needed; a NaN
    estimate (none yet) passes the selector's held steering through."""
    system = FailSafeSteering(TRACK, CONFIG.vehicle, from_estimate=True)
    context = system.CreateDefaultContext()
    assert context.num_discrete_state_groups() == 0
    assert not any(system.get_input_port(i).get_name() in ("gps", "gps_trusted")
                   for i in range(system.num_input_ports()))
    out = lambda selected, estimate: (
        system.GetInputPort("control").FixValue(context, [0.3, -0.5]),
        system.GetInputPort("selected").FixValue(context, [selected]),
        system.GetInputPort("estimate").FixValue(context, np.asarray(estimate, dtype=float)),
        system.GetOutputPort("control").Eval(context).tolist())[-1]
    assert out(0, IN_THE_TURN) == [0.3, -0.5]
    assert out(FAIL_SAFE, IN_THE_TURN) == [pytest.approx(system.steering(IN_THE_TURN)), -0.5]
    assert out(FAIL_SAFE, np.full(7, np.nan)) == [0.3, -0.5]


def test_stanley_steers_with_the_turn_and_back_toward_the_line():
    system, _ = make()
    on_line = system.steering(IN_THE_TURN)
    wheelbase = CONFIG.vehicle.lf_m + CONFIG.vehicle.lr_m
    curvature = 1.0 / CONFIG.track.radius_m
    assert on_line == pytest.approx(np.arctan(wheelbase * curvature) /
                                    CONFIG.vehicle.steer_rad_per_unit)
    s = CONFIG.track.straight_length_m + 3.0
    outside = TRACK.start_state(5.0, s, lateral=-0.5)  # Right of the line: outside a left turn.
    inside = TRACK.start_state(5.0, s, lateral=0.5)
    assert system.steering(outside) > on_line > system.steering(inside)
    turned_out = TRACK.start_state(5.0, s, heading=-0.2)
    assert system.steering(turned_out) > on_line


def test_the_selector_says_which_learners_it_trusts():
    selector = MinVarianceSelector(("gps", "left"), calibrated={"gps": 1.0, "left": 1.0})
    context = selector.CreateDefaultContext()
    for name, u, var in (("gps", [0.1, 0.2], [0.5, 0.5]), ("left", [np.nan, 0.2], [0.1, 0.1])):
        selector.GetInputPort(f"{name}_control").FixValue(context, u)
        selector.GetInputPort(f"{name}_variance").FixValue(context, var)
        selector.GetInputPort(f"{name}_suspect").FixValue(context, [0.0])  # The default flags.
    assert selector.GetOutputPort("gps_trusted").Eval(context)[0] == 1.0
    assert selector.GetOutputPort("left_trusted").Eval(context)[0] == 0.0
    selector.GetInputPort("gps_suspect").FixValue(context, [1.0])  # Its monitor or density.
    assert selector.GetOutputPort("gps_trusted").Eval(context)[0] == 0.0
    selector.GetInputPort("gps_suspect").FixValue(context, [0.0])
    selector.GetInputPort("gps_variance").FixValue(context, [2.0, 0.5])
    assert selector.GetOutputPort("gps_trusted").Eval(context)[0] == 0.0
