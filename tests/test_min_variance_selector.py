import numpy as np
import pytest

from ebnn_drake.config import TICK_S, MonitorConfig
from ebnn_drake.systems.min_variance_selector import FAIL_SAFE, MinVarianceSelector, SelectorConfig

NAMES = ("gps", "left", "right")


def plain(**config):
    """The selection rule alone: no density gate, no monitors (tested apart below)."""
    return SelectorConfig(**{"density_gate": False, "monitors": MonitorConfig(enabled=False),
                             **config})
U = {"gps": [0.1, 0.3], "left": [0.2, 0.4], "right": [-0.3, 0.5]}


def make(variances, u=U, calibrated=None, **config):
    config = plain(**{"fail_safe": "off" if calibrated is None else "calibrated", **config})
    selector = MinVarianceSelector(NAMES, config, calibrated)
    context = selector.CreateDefaultContext()
    set_inputs(selector, context, variances, u)
    return selector, context


def set_inputs(selector, context, variances, u=U):
    for name in NAMES:
        selector.GetInputPort(f"{name}_control").FixValue(context, u[name])
        selector.GetInputPort(f"{name}_variance").FixValue(context, variances[name])


def outputs(selector, context):
    return (selector.GetOutputPort("control").Eval(context).tolist(),
            int(selector.GetOutputPort("selected").Eval(context)[0]))


def test_min_variance_drives_with_the_least_steering_variance():
    selector, context = make({"gps": [0.5, 0.0], "left": [0.1, 9.0], "right": [0.2, 0.0]})
    assert outputs(selector, context) == (U["left"], 1)
    selector, context = make({"gps": [0.5, 0.0], "left": [0.1, 9.0], "right": [0.2, 0.0]},
                             rank_by="sum")
    assert outputs(selector, context) == (U["right"], 2)


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_non_finite_learner_is_never_selected(bad):
    selector, context = make({"gps": [bad, 0.0], "left": [0.3, 0.1], "right": [0.2, 0.1]})
    assert outputs(selector, context)[1] == 2
    u = {**U, "right": [bad, 0.5]}
    selector, context = make({"gps": [0.5, 0.0], "left": [0.3, 0.1], "right": [0.2, 0.1]}, u)
    assert outputs(selector, context)[1] == 1  # A NaN mean with a small variance: skipped.


def test_ties_go_to_the_lower_index():
    selector, context = make({"gps": [0.2, 0.0], "left": [0.1, 0.0], "right": [0.1, 0.0]})
    assert outputs(selector, context)[1] == 1


def test_inverse_variance_is_the_weighted_mean():
    var = {"gps": [1.0, 1.0], "left": [1.0, 2.0], "right": [2.0, 4.0]}
    selector, context = make(var, strategy="inverse_variance")
    control, selected = outputs(selector, context)
    w = 1.0 / np.array([var[n] for n in NAMES])
    expected = (w * np.array([U[n] for n in NAMES])).sum(0) / w.sum(0)
    np.testing.assert_allclose(control, expected)
    assert selected == 0


def test_fail_safe_stops_when_every_learner_is_unsure():
    selector, context = make({"gps": [5.0, 0], "left": [np.nan, 0], "right": [3.0, 0]},
                             fail_safe="fixed", fail_safe_variance=1.0)
    assert outputs(selector, context) == ([0.0, -0.5], FAIL_SAFE)


def test_calibrated_fail_safe_holds_the_last_steering_and_drives_on():
    calibrated = {"gps": 0.01, "left": 0.2, "right": 0.3}
    selector, context = make({"gps": [0.05, 0], "left": [0.1, 0], "right": [0.4, 0]},
                             calibrated=calibrated)
    unsure = {"gps": [0.05, 0], "left": [0.25, 0], "right": [0.4, 0]}  # All above their own.
    assert tick(selector, context, {"gps": [0.05, 0], "left": [0.1, 0], "right": [0.4, 0]}) == 0
    assert tick(selector, context, unsure) == FAIL_SAFE
    set_inputs(selector, context, unsure)
    assert outputs(selector, context) == ([U["gps"][0], -0.5], FAIL_SAFE)  # GPS steered last.
    assert tick(selector, context, unsure) == FAIL_SAFE
    # Left is back below its threshold after two ticks above it: its share of trusted ticks
    # (0.5 s's average: 0.81) climbs back to TRUST_TO_DRIVE in 7 ticks, then it drives on, by
    # the least variance (GPS's). After a single tick above (0.9) at once.
    back = {"gps": [0.05, 0], "left": [0.15, 0], "right": [0.4, 0]}
    assert [tick(selector, context, back) for _ in range(7)] == [FAIL_SAFE] * 6 + [0]
    fresh, fresh_context = make(back, calibrated=calibrated)
    assert [tick(fresh, fresh_context, v) for v in (back, unsure, back)] == [0, FAIL_SAFE, 0]
    # Trusted on every other tick (an intermittent fault): its share stays below
    # TRUST_TO_DRIVE and the stop holds; trusted for long enough, it drives on.
    flicker = [tick(selector, context, unsure if k % 2 else back) for k in range(40)]
    assert flicker[-20:] == [FAIL_SAFE] * 20
    steady = [tick(selector, context, back) for _ in range(40)]
    assert steady[-1] == 0 and FAIL_SAFE in steady and steady.index(0) > 10
    selector, context = make(unsure, calibrated=calibrated, fail_safe_trust_s=0.0)
    flicker = [tick(selector, context, unsure if k % 2 else back) for k in range(40)]
    assert flicker[-2:] == [0, FAIL_SAFE]  # The rule before: at the first trusted tick.
    with pytest.raises(ValueError, match="calibrated thresholds of \\['right'\\]"):
        MinVarianceSelector(NAMES, plain(), {"gps": 1.0, "left": 1.0})
    with pytest.raises(ValueError, match="fail_safe must be"):
        SelectorConfig(fail_safe="sometimes").validate()


def test_a_departure_stops_the_car_without_costing_the_learners_their_trust():
    """While departing the stop is engaged whoever could drive; once the flag clears the
    learners drive on at once (their own shares never fell), where the rule before (the flag
    in every learner's flags) held the stop until their shares had rebuilt: 0.9 s after 0.5 s
    of the flag."""
    calibrated = {"gps": 0.01, "left": 0.2, "right": 0.3}
    sure = {"gps": [0.005, 0], "left": [0.1, 0], "right": [0.2, 0]}
    for counts, after in ((False, [0] * 18), (True, [FAIL_SAFE] * 17 + [0])):
        selector, context = make(sure, calibrated=calibrated, monitors=MonitorConfig(),
                                 departure_counts_as_distrust=counts)
        for name in NAMES:
            selector.GetInputPort(f"{name}_suspect").FixValue(context, [0.0])
        ports = [f"{n}_suspect" for n in NAMES] if counts else ["departing"]
        assert tick(selector, context, sure) == 0
        for port in ports:
            selector.GetInputPort(port).FixValue(context, [1.0])
        assert [tick(selector, context, sure) for _ in range(10)] == [FAIL_SAFE] * 10
        for port in ports:
            selector.GetInputPort(port).FixValue(context, [0.0])
        assert [tick(selector, context, sure) for _ in range(18)] == after, counts


def test_too_fast_brakes_while_the_learner_chosen_steers():
    """The too_fast input caps the throttle at the stop's and is no distrust: the selection,
    the steering and the trust shares are those without it; under the stop it changes nothing."""
    calibrated = {"gps": 0.01, "left": 0.2, "right": 0.3}
    sure = {"gps": [0.005, 0], "left": [0.1, 0], "right": [0.2, 0]}
    unsure = {name: [1.0, 0] for name in NAMES}
    selector, context = make(sure, calibrated=calibrated)
    selector.GetInputPort("too_fast").FixValue(context, [1.0])
    assert outputs(selector, context) == ([U["gps"][0], -0.5], 0)
    braking = dict(U, gps=[0.1, -0.8])  # A learner braking harder keeps its throttle.
    set_inputs(selector, context, sure, braking)
    assert outputs(selector, context) == (braking["gps"], 0)
    set_inputs(selector, context, sure)
    assert [tick(selector, context, sure) for _ in range(5)] == [0] * 5
    np.testing.assert_array_equal(context.get_discrete_state_vector().value()[4:], 1.0)
    assert tick(selector, context, unsure) == FAIL_SAFE
    assert outputs(selector, context)[0][1] == -0.5
    with pytest.raises(ValueError, match="departure_grip_action must be one of"):
        plain(monitors=MonitorConfig(departure_grip_action="slow")).validate()


def tick(selector, context, variances):
    set_inputs(selector, context, variances)
    selected = outputs(selector, context)[1]
    context.SetDiscreteState(selector.EvalUniquePeriodicDiscreteUpdate(context).value())
    context.SetTime(context.get_time() + TICK_S)
    return selected


def test_hysteresis_needs_a_margin_or_a_dwell_time():
    selector = MinVarianceSelector(NAMES, plain(strategy="hysteresis", margin=0.3,
                                                         dwell_s=0.2, fail_safe="off"))
    context = selector.CreateDefaultContext()
    gps_best = {"gps": [0.10, 0], "left": [0.5, 0], "right": [0.5, 0]}
    left_slightly = {"gps": [0.10, 0], "left": [0.09, 0], "right": [0.5, 0]}
    left_much = {"gps": [0.10, 0], "left": [0.05, 0], "right": [0.5, 0]}
    assert tick(selector, context, gps_best) == 0
    # 10% better: stays with GPS until left has been better for the 0.2 s dwell (4 ticks).
    assert [tick(selector, context, left_slightly) for _ in range(5)] == [0, 0, 0, 1, 1]
    assert tick(selector, context, gps_best) == 0  # GPS beats left by > 30%: switch back.
    assert tick(selector, context, left_much) == 1   # 50% better: switch at once.
    # Plain min_variance switches on the first tick.
    at_once = MinVarianceSelector(NAMES, plain(fail_safe="off"))
    at_once_context = at_once.CreateDefaultContext()
    assert [tick(at_once, at_once_context, v) for v in (gps_best, left_slightly)] == [0, 1]


def test_unknown_strategy():
    with pytest.raises(ValueError, match="unknown selector"):
        MinVarianceSelector(NAMES, plain(strategy="vote"))


@pytest.mark.parametrize("flags", [{"monitors": MonitorConfig(enabled=True)},
                                   {"density_gate": True}])
def test_a_suspect_learner_is_passed_over(flags):
    """Flagged by its sensor's monitor or by its density gate, or both (their sum)."""
    selector = MinVarianceSelector(NAMES, plain(fail_safe="off", **flags))
    context = selector.CreateDefaultContext()
    set_inputs(selector, context, {"gps": [0.1, 0], "left": [0.2, 0], "right": [0.3, 0]})
    for name, flag in (("gps", 2.0), ("left", 0.0), ("right", 0.0)):
        selector.GetInputPort(f"{name}_suspect").FixValue(context, [flag])
    assert outputs(selector, context) == (U["left"], 1)
    for name in NAMES:
        selector.GetInputPort(f"{name}_suspect").FixValue(context, [1.0])
    assert outputs(selector, context)[1] == FAIL_SAFE  # Every sensor suspect: stop.
    assert not MinVarianceSelector(NAMES, plain(fail_safe="off")).HasInputPort(
        "gps_suspect")
