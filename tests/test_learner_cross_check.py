import json

import numpy as np
import pytest

from ebnn_drake.config import MonitorConfig
from ebnn_drake.monitor_replay import main
from ebnn_drake.systems.learner_cross_check import LearnerCrossCheck
from ebnn_drake.systems.min_variance_selector import SelectorConfig

NAMES = ("gps", "left", "right")
VAR = [0.01, 0.01]  # Steering std 0.1: two learners' difference has std 0.141.


def check(steer, variances=None, suspect=None, thresholds=None, sigmas=3.0, rank_by="steer"):
    """({learner: suspect}, {learner: disagreement}) for steering means ``steer``."""
    config = SelectorConfig(cross_check_sigmas=sigmas, rank_by=rank_by)
    system = LearnerCrossCheck(NAMES, config, thresholds)
    context = system.CreateDefaultContext()
    for i, name in enumerate(NAMES):
        system.GetInputPort(f"{name}_control").FixValue(context, [steer[i], 0.5])
        system.GetInputPort(f"{name}_variance").FixValue(
            context, VAR if variances is None else variances[i])
        if suspect is not None:
            system.GetInputPort(f"{name}_suspect").FixValue(context, [suspect[i]])
    return ({n: system.GetOutputPort(f"{n}_suspect").Eval(context)[0] for n in NAMES},
            {n: system.GetOutputPort(f"{n}_disagreement").Eval(context)[0] for n in NAMES})


def test_the_learner_that_disagrees_with_two_that_agree_is_flagged():
    flags, score = check([0.5, 0.0, 0.05])
    assert flags == {"gps": 1.0, "left": 0.0, "right": 0.0}
    assert score["gps"] == pytest.approx(0.45 / np.sqrt(0.02))  # Its nearer other, right.
    assert score["left"] == score["right"] == 0.0  # Their others (gps with one) disagree.


def test_agreement_within_the_limit_flags_nothing():
    flags, score = check([0.3, 0.0, 0.15])  # 2.1 and 1.1 sigmas apart: within 3.
    assert set(flags.values()) == {0.0}
    assert score["gps"] == pytest.approx(0.15 / np.sqrt(0.02))


def test_a_confident_learner_is_judged_in_its_own_small_std():
    # The same gap of 0.2 is 1.4 sigmas for learners of std 0.1, 4.5 for ones of std 0.03.
    small = [[9e-4, 0.01]] * 3
    assert check([0.2, 0.0, 0.0])[0]["gps"] == 0.0
    assert check([0.2, 0.0, 0.0], small)[0]["gps"] == 1.0


def test_flags_pass_through_and_a_flagged_learner_is_no_witness():
    # Left is flagged by its monitor: gps and right are two; of two, neither is judged.
    flags, score = check([0.5, 0.0, 0.05], suspect=[0.0, 1.0, 0.0])
    assert flags == {"gps": 0.0, "left": 1.0, "right": 0.0}
    assert set(score.values()) == {0.0}


def test_a_learner_above_its_fail_safe_threshold_is_no_witness():
    flags, _ = check([0.5, 0.0, 0.05], thresholds=[1.0, 1.0, 0.001])
    assert flags["gps"] == 0.0


def test_a_non_finite_learner_is_flagged_and_no_witness():
    flags, _ = check([np.nan, 0.0, 0.05])
    assert flags["gps"] == 1.0 and flags["left"] == flags["right"] == 0.0


def test_rank_by_sum_uses_the_larger_of_steering_and_throttle():
    variances = [[0.01, 1e-4]] * 3  # Throttles all 0.5: equal; steering 0.2 apart.
    assert check([0.2, 0.0, 0.0], variances, rank_by="sum")[0]["gps"] == 0.0
    assert check([0.2, 0.0, 0.0], [[1e-3, 1e-4]] * 3, rank_by="sum")[0]["gps"] == 1.0


def test_a_negative_limit_is_refused():
    with pytest.raises(ValueError, match="cross_check_sigmas"):
        SelectorConfig(cross_check_sigmas=-1.0, monitors=MonitorConfig()).validate()


def test_monitor_replay_counts_what_the_cross_check_would_flag(tmp_path, capsys):
    """On a logged drive without it: the GPS learner drives a faulted tick on which it is 5
    sigmas from the agreeing camera nets (flagged), and a clean one 2 sigmas off (not)."""
    n = 4  # The last row is never decided.
    log = {"time": np.arange(n) * 0.05, "selected": np.zeros((n, 1))}
    for i, name in enumerate(NAMES):
        steer = [0.0, 2 * np.sqrt(0.02), 5 * np.sqrt(0.02), 0.0] if name == "gps" else [0.0] * n
        log[f"{name}_control"] = np.c_[steer, np.full(n, 0.5)]
        log[f"{name}_variance"] = np.tile(VAR, (n, 1))
        log[f"{name}_trusted"] = np.ones((n, 1))
        faulted = [0, 0, 1, 0] if name == "gps" else [0] * n
        log[f"{name}_fault"] = np.c_[faulted, faulted]
        log[f"{name}_fault_present"] = np.c_[faulted]
    np.savez(tmp_path / "log.npz", **log)
    main(["--cross-check", str(tmp_path / "*.npz"), "3.0"])
    out = json.loads(capsys.readouterr().out)
    assert out["clean_ticks"] == 2 and out["clean_flags"] == 0
    assert out["clean_largest_disagreement"] == pytest.approx(2.0, abs=1e-3)
    assert out["faults"] == {"gps jump": {"material": 1, "driven": 1, "driven_flagged": 1}}
    assert [d["first_changed_tick"] for d in out["drives_changed"]] == [2]
