"""The arithmetic of a drive's results: learner usage per lap block, switches, lap times, and
the replay trail."""

from types import SimpleNamespace

import numpy as np
import pytest
from conftest import SMALL_TRACK

from ebnn_drake.faults import FaultWindow, Scenario
from ebnn_drake.results import learner_usage, logged_learners, summarize
from ebnn_drake.systems.lap_monitor import RunOutcome
from ebnn_drake.track import OvalTrack

TRACK = OvalTrack(SMALL_TRACK)
# 11 ticks in lap 1, 10 in lap 2, 10 in lap 3 (spacing 1/10.25 lap), then the undecided row.
S = np.mod(np.arange(32) * TRACK.lap_length / 10.25 + 3.0, TRACK.lap_length)
SELECTED = np.array([0] * 11 + [1] * 5 + [2] * 5 + [0] * 8 + [-1] * 2 + [np.nan])[:, None]
WORLD = SimpleNamespace(track=TRACK, scenario=Scenario("gps_lap_2", 3, [
    FaultWindow("gps", "jump", 1, 2, "laps", 0.7)]))


def test_usage_per_lap_block_and_switches():
    arrays = {"selected": SELECTED, "frenet": np.column_stack([S, np.zeros((32, 2))])}
    usage = learner_usage(arrays, WORLD, ["gps", "left", "right"])
    assert usage["switches"] == 4  # gps -> left -> right -> gps -> stop; the NaN row is not.
    assert usage["usage"]["overall"] == {"gps": 61.29, "left": 16.13, "right": 16.13,
                                         "fail_safe": 6.45}  # 19, 5, 5, 2 of 31 ticks.
    clean_1, gps_2, clean_3 = usage["usage"]["blocks"]
    assert (clean_1["laps"], clean_1["faulted"], clean_1["ticks"]) == ([1, 1], [], 11)
    assert clean_1["usage"] == {"gps": 100.0, "left": 0.0, "right": 0.0, "fail_safe": 0.0}
    assert (gps_2["laps"], gps_2["faulted"], gps_2["ticks"]) == ([2, 2], ["gps"], 10)
    assert gps_2["usage"] == {"gps": 0.0, "left": 50.0, "right": 50.0, "fail_safe": 0.0}
    assert clean_3["usage"] == {"gps": 80.0, "left": 0.0, "right": 0.0, "fail_safe": 20.0}


def test_usage_of_a_block_never_reached_is_none():
    arrays = {"selected": SELECTED[:12], "frenet": np.column_stack([S[:12], np.zeros((12, 2))])}
    blocks = learner_usage(arrays, WORLD, ["gps", "left", "right"])["usage"]["blocks"]
    assert blocks[2]["ticks"] == 0 and set(blocks[2]["usage"].values()) == {None}


def test_summary_counts_laps_and_times_them_from_the_crossings():
    time = np.arange(32) * 0.5
    state = np.zeros((32, 7))
    state[:, 4] = 4.0
    arrays = {"time": time, "state": state,
              "frenet": np.column_stack([S, np.full(32, 0.1), np.zeros(32)])}
    world = SimpleNamespace(track=TRACK, scenario=WORLD.scenario,
                            config=SimpleNamespace(target_speed_mps=5.0, seed=3,
                                                   track=SMALL_TRACK))
    summary = summarize(arrays, world, RunOutcome(), "expert", wall_s=2.0, timed_s=8.0)
    assert summary["laps_completed"] == 3
    assert summary["lap_times_s"] == pytest.approx([5.125, 5.125, 5.125], abs=1e-3)
    assert summary["rms_lateral_error_m"] == pytest.approx(0.1)
    assert summary["mean_speed_mps"] == 4.0 and summary["realtime_factor"] == 4.0
    assert summary["sim_time_s"] == pytest.approx(15.55)
    assert not summary["crashed"] and summary["seed"] == 3


def test_logged_learners_in_learner_order():
    assert logged_learners({"right_variance": 0, "gps_variance": 0, "state": 0}) == [
        "gps", "right"]


def test_replay_trail_is_coloured_by_the_learner_driving():
    from pydrake.geometry import StartMeshcat

    from ebnn_drake.results import add_trail
    meshcat = StartMeshcat()
    ticks = 7
    arrays = {"state": np.column_stack([np.arange(ticks), np.zeros((ticks, 6))]),
              "selected": np.array([[0], [0], [2], [2], [-1], [0], [np.nan]]),
              **{f"{n}_variance": np.ones((ticks, 2)) for n in ("gps", "left", "right")}}
    add_trail(meshcat, arrays, "ensemble")
    assert meshcat.HasPath("/trail/gps") and meshcat.HasPath("/trail/right")
    assert meshcat.HasPath("/trail/fail_safe") and not meshcat.HasPath("/trail/left")
    add_trail(meshcat, {"state": arrays["state"]}, "expert")
    assert meshcat.HasPath("/trail/expert")
