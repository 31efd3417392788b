"""A short closed-loop ensemble run through the real path: checkpoints → BnnPolicy ×3 →
MinVarianceSelector → plant, with a fault window, the outputs it writes, and the errors a user
can hit with the learners' checkpoints."""

import json
from pathlib import Path

import numpy as np
import pytest
from conftest import save_tiny_learner

from ebnn_drake.cli import main
from ebnn_drake.config import LEARNERS, MonitorConfig, load_config
from ebnn_drake.faults import FaultWindow, Scenario, load_scenario
from ebnn_drake.files import write_json
from ebnn_drake.learning.calibration import CALIBRATION
from ebnn_drake.learning.density import DENSITY
from ebnn_drake.monitor_replay import cross_check_scores, replay
from ebnn_drake.run import drive
from ebnn_drake.systems.min_variance_selector import FAIL_SAFE, SelectorConfig
from ebnn_drake.weights import shipped_models


def test_ensemble_run_logs_usage_and_variances(small, tiny_models, tmp_path):
    scenario = Scenario("gps_now", 1, [FaultWindow("gps", "dropout", 0.0, 0.5, "seconds", 1.0)])
    summary = drive(small, "ensemble", 1, scenario, tmp_path, models_dir=tiny_models,
                    progress=False, replay=False, max_time_s=3.0)
    overall = summary["usage"]["overall"]
    assert sum(v for v in overall.values()) == pytest.approx(100.0, abs=0.1)
    assert summary["usage"]["blocks"]
    log = np.load(tmp_path / "log.npz")
    selected = log["selected"][:-1, 0]
    assert summary["switches"] == np.count_nonzero(selected[1:] != selected[:-1])
    assert overall["gps"] == pytest.approx(100 * np.mean(selected == 0), abs=0.01)
    dropout_ticks = log["gps_fault_present"][:-1, 0] > 0
    assert dropout_ticks.any()
    assert np.all(selected[dropout_ticks] != 0)  # NaN GPS: never selected.
    for index, learner in enumerate(LEARNERS):  # It drove with the learner it selected.
        driving = selected == index
        np.testing.assert_array_equal(log["control"][:-1][driving],
                                      log[f"{learner}_control"][:-1][driving])
    np.testing.assert_allclose(log["left_variance"], log["left_epistemic"]
                               + log["left_aleatoric"], rtol=1e-5)
    for name in ("trajectory.png", "variance.png", "summary.json"):
        assert (tmp_path / name).stat().st_size > 0
    assert json.loads((tmp_path / "summary.json").read_text())["controller"] == "ensemble"


def drive_args(models, tmp_path, controller="gps"):
    return ["drive", "--controller", controller, "--models", str(models), "--laps", "1",
            "--no-replay", "--out", str(tmp_path / "o")]


def test_missing_or_corrupt_checkpoint_is_exit_2(tmp_path, capsys):
    assert main(drive_args(tmp_path, tmp_path)) == 2
    assert "no checkpoint" in capsys.readouterr().err
    (tmp_path / "gps").mkdir()
    (tmp_path / "gps" / "checkpoint.pt").write_bytes(b"not a checkpoint")
    assert main(drive_args(tmp_path, tmp_path)) == 2
    assert "corrupt" in capsys.readouterr().err


def test_a_learner_from_a_missing_models_directory_is_exit_2(tmp_path, capsys):
    missing = tmp_path / "no_models"
    assert main(["drive", "--controller", "left", "--models", str(missing),
                 "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert str(missing) in err and len(err.splitlines()) == 1


@pytest.mark.parametrize("controller", ["left", "ensemble"])
def test_a_learner_in_the_wrong_slot_is_a_one_line_exit_2(tiny_models, tmp_path, capsys,
                                                          controller):
    """A GPS checkpoint placed under left/: the error names the file and both learners."""
    models = tmp_path / "models"
    for learner in ("gps", "right"):
        (models / learner).mkdir(parents=True)
        (models / learner / "checkpoint.pt").write_bytes(
            (tiny_models / learner / "checkpoint.pt").read_bytes())
    save_tiny_learner(models / "left" / "checkpoint.pt", "gps")
    assert main(drive_args(models, tmp_path, controller)) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert "left/checkpoint.pt holds the gps learner, not the left learner" in err
    assert not (tmp_path / "o").exists()


def test_a_learner_without_calibration_is_a_one_line_exit_2(tiny_models, tmp_path, capsys):
    models = tmp_path / "models"
    for learner in LEARNERS:
        (models / learner).mkdir(parents=True)
        for name in ("checkpoint.pt", DENSITY, *([CALIBRATION] if learner != "right" else [])):
            (models / learner / name).symlink_to(tiny_models / learner / name)
    assert main(drive_args(models, tmp_path, "ensemble")) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "ebnn-drake calibrate --models" in err
    assert main([*drive_args(models, tmp_path, "ensemble"), "--fail-safe", "off"]) == 0


def test_the_density_gate_without_a_density_is_a_one_line_exit_2(tiny_models, tmp_path,
                                                                 capsys):
    models = tmp_path / "models"
    for learner in LEARNERS:
        (models / learner).mkdir(parents=True)
        for name in ("checkpoint.pt", CALIBRATION, *([DENSITY] if learner != "right" else [])):
            (models / learner / name).symlink_to(tiny_models / learner / name)
    args = [*drive_args(models, tmp_path, "ensemble"), "--monitors", "on"]
    assert main([*args, "--density-gate", "on"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "feature density of ['right']" in err
    assert "ebnn-drake calibrate" in err and not (tmp_path / "o").exists()


def stop_in_a_turn(tmp_path, stop_steering, monitors=False):
    """The shipped learners from the middle of a turn at speed; GPS is the only learner below
    its (here made-up) threshold until its fix drops out at 0.5 s. (The car starts without
    the turn's yaw rate and drifts outward at first: with the dropout at 1 s it was ~1 m out
    at the onset, and holding the steering one drive seed in three left the track.) Returns
    (config, summary, log)."""
    config = load_config()
    config.start_progress_m = config.track.straight_length_m + 3.0  # Into the first turn.
    config.initial_speed_mps = config.target_speed_mps
    models = tmp_path / "models"
    for learner, threshold in (("gps", 1.0), ("left", 0.0), ("right", 0.0)):
        (models / learner).mkdir(parents=True)
        (models / learner / "checkpoint.pt").symlink_to(
            Path(shipped_models()) / learner / "checkpoint.pt")
        write_json(models / learner / CALIBRATION, {"fail_safe_variance": {"steer": threshold}})
    scenario = Scenario("gps_lost", 1, [FaultWindow("gps", "dropout", 0.5, 1e3, "seconds")])
    summary = drive(config, "ensemble", 1, scenario, tmp_path / "out", models_dir=models,
                    progress=False, replay=False, max_time_s=6.0,
                    selector_config=SelectorConfig(  # The stop alone: the thresholds force it.
                        stop_steering=stop_steering, density_gate=False,
                        monitors=MonitorConfig(enabled=monitors)))
    assert not summary["crashed"] and summary["stopped_safely"]
    assert summary["fail_safe_engaged_s"] == pytest.approx(0.5)
    assert summary["stopped_at_s"] < 0.5 + 3.0
    return config, summary, np.load(tmp_path / "out" / "log.npz")


def test_fail_safe_holding_the_steering_stops_on_the_arc_of_a_turn(tmp_path):
    config, summary, log = stop_in_a_turn(tmp_path, "hold")
    stopped = log["time"] > summary["stopped_at_s"]
    assert np.abs(log["frenet"][stopped, 1]).max() < config.track.width_m / 2
    assert np.all(log["selected"][:-1, 0][log["time"][:-1] >= 0.5] == -1)
    steer = log["control"][:-1, 0]
    engaged = np.flatnonzero(log["time"][:-1] >= 0.5)
    assert abs(steer[engaged[0] - 1]) > 0.1  # Steering into the turn...
    np.testing.assert_array_equal(steer[engaged], steer[engaged[0] - 1])  # ...held.


@pytest.mark.parametrize("monitors", [False, True])
def test_fail_safe_steering_along_the_track_stops_nearer_the_line(tmp_path, monitors):
    """The stop steers from the state dead-reckoned from the last fix (its own, or with the
    monitors the GPS monitor's estimate): holding the steering this drive's car got 1.10 m off
    the line (0.36 m at the onset), steering 0.75 m."""
    _, _, log = stop_in_a_turn(tmp_path, "track", monitors)
    after = log["time"] >= 0.5
    assert np.abs(log["frenet"][after, 1]).max() < 0.9
    steer = log["control"][:-1, 0][after[:-1]]
    assert np.ptp(steer) > 0.1  # Steered, not held.


def test_sensor_monitors_pass_over_a_stale_gps_fix(tmp_path):
    """The shipped learners with the monitors on: while the GPS fix is frozen (1-3 s) the GPS
    learner never drives once its monitor has seen the fix stand still, and once fresh fixes
    return to the car's motion they are passed again."""
    config = load_config()
    config.initial_speed_mps = config.target_speed_mps
    selector = SelectorConfig(monitors=MonitorConfig(enabled=True))
    scenario = Scenario("stale", 1, [FaultWindow("gps", "freeze", 1.0, 3.0, "seconds")])
    drive(config, "ensemble", 1, scenario, tmp_path, selector_config=selector, progress=False,
          replay=False, max_time_s=4.0, models_dir=shipped_models())
    log = np.load(tmp_path / "log.npz")
    suspect, selected = log["gps_suspect"][:-1, 0] > 0, log["selected"][:-1, 0]
    frozen = log["gps_fault_present"][:-1, 0] > 0
    # Suspect from (at the latest) the second frozen fix on; passed again at the second fresh
    # fix (the stale ones are still in the monitor's 2 s window); never before.
    last_frozen = np.flatnonzero(frozen)[-1]
    assert suspect[frozen][1:].all() and not suspect[last_frozen + 3:].any()
    assert not suspect[:np.flatnonzero(frozen)[0]].any()
    assert not np.any(selected[suspect] == 0)
    assert {"left_suspect", "right_suspect"} <= set(log)
    # The monitor replayed on the logged fixes and controls is the monitor in the loop.
    np.testing.assert_array_equal(replay(log["gps"], log["control"])[:-1], suspect)


def test_the_gps_monitor_dead_reckons_with_the_control_applied(tmp_path):
    """The GPS fix frozen and then both cameras frozen: the fail-safe stop engages while the GPS
    monitor carries its last passed fix through the controls. Replayed on the logged fixes and
    controls, its flags and its estimate are the loop's, tick for tick: every monitor's flag
    reaches the other systems a tick late, as the learners' outputs do (a frame flag held in
    an unrestricted update reached them a tick early, with a control never applied)."""
    config = load_config()
    config.initial_speed_mps = config.target_speed_mps
    selector = SelectorConfig(monitors=MonitorConfig(enabled=True))
    scenario = Scenario("blind", 1, [FaultWindow("gps", "freeze", 1.0, 3.0, "seconds"),
                                     FaultWindow("left", "frozen", 1.5, 3.0, "seconds"),
                                     FaultWindow("right", "frozen", 1.5, 3.0, "seconds")])
    drive(config, "ensemble", 1, scenario, tmp_path, selector_config=selector, progress=False,
          replay=False, max_time_s=3.0, models_dir=shipped_models())
    log = np.load(tmp_path / "log.npz")
    assert np.any(log["selected"][:-1, 0] == FAIL_SAFE)
    flags, estimate = replay(log["gps"], log["control"], estimates=True)
    np.testing.assert_array_equal(flags[:-1], log["gps_suspect"][:-1, 0])
    np.testing.assert_allclose(estimate[:-1], log["gps_estimate"][:-1], atol=1e-9)


def test_the_cross_check_alone_passes_over_a_drifting_gps_learner(tmp_path):
    """The shipped learners, no monitor and no density gate, the cross-check at 3 sigmas: the
    GPS fix drifts from 0.5 s at 0.2 m/s; once the GPS net's steering is more than 3 sigmas
    from the two camera nets' (which agree), it is passed over; nothing is flagged before."""
    config = load_config()
    config.initial_speed_mps = config.target_speed_mps
    selector = SelectorConfig(cross_check_sigmas=3.0, density_gate=False,
                              monitors=MonitorConfig(enabled=False))
    scenario = Scenario("drift", 1, [FaultWindow("gps", "drift", 0.5, 4.0, "seconds")])
    drive(config, "ensemble", 1, scenario, tmp_path, selector_config=selector, progress=False,
          replay=False, max_time_s=4.0, models_dir=shipped_models())
    log = np.load(tmp_path / "log.npz")
    selected = log["selected"][:-1, 0]
    onset = np.flatnonzero(log["gps_fault_present"][:-1, 0] > 0)[0]
    for index, learner in enumerate(LEARNERS):
        flagged = log[f"{learner}_disagreement"][:-1, 0] > 3.0
        assert not flagged[:onset].any() and not np.any(selected[flagged] == index)
    assert np.count_nonzero(log["gps_disagreement"][onset:-1, 0] > 3.0) >= 5
    # Replayed on the logged outputs (monitor_replay --cross-check), it is the one in the loop.
    np.testing.assert_allclose(cross_check_scores(dict(log), 3.0), np.stack(
        [log[f"{learner}_disagreement"][:-1, 0] for learner in LEARNERS], axis=1))


def test_on_an_oval_the_learners_never_saw_the_departure_monitor_takes_the_car(tmp_path):
    """The shipped learners trained on the default oval only (cpu, the default before
    cpu_ovals), on a tighter one (4.5 m radius): they leave it in the first turn; the
    TrackDepartureMonitor hands the car to the fail-safe stop first (docs/results/other_tracks),
    at 4.75 s. What follows is the closed loop's to decide and moves with float rounding: on
    the VM of 2026-12-16 the stop let go after 1 s, took the car again and stood at 14.5 s; on
    the VM of 2026-12-21 (the same code) it let go after 41 ticks and the car finished the
    lap. Either way it stays on the track, which is what is asserted."""
    config = load_config()
    config.track.straight_length_m, config.track.radius_m = 10.0, 4.5
    summaries = {fraction: drive(
        config, "ensemble", 1, Scenario("clean", 1, []), tmp_path / str(fraction),
        models_dir=shipped_models("cpu"), progress=False, replay=False, max_time_s=20.0,
        selector_config=SelectorConfig(monitors=MonitorConfig(departure_fraction=fraction)))
        for fraction in (0.0, 0.4)}
    assert summaries[0.0]["crashed"] and summaries[0.0]["fail_safe_ticks"] < 10
    assert not summaries[0.4]["crashed"] and summaries[0.4]["fail_safe_ticks"] >= 10
    assert summaries[0.4]["fail_safe_engaged_s"] < summaries[0.0]["crash_time_s"]
    log = np.load(tmp_path / "0.4" / "log.npz")
    assert log["departing"][:, 0].any()
    assert np.abs(log["frenet"][:, 1]).max() < config.track.width_m / 2


def test_a_car_too_fast_for_a_tight_turn_brakes_steered_by_the_learner_driving(tmp_path):
    """fault_matrix_unseen3's oval (4.5 m turns), the GPS jumped from 6 s: the camera nets
    drive and take the first turn above the grip check's limit (at 0.7 of the grip here, 5.5
    m/s, so that they do with any float rounding). With the brake (the default) the learner
    driving steers on those ticks at the stop's throttle; with the stop it is the fail-safe
    (docs/results/grip_brake)."""
    config = load_config()
    config.track.straight_length_m, config.track.radius_m, config.track.width_m = 22.0, 4.5, 3.2
    config.gps.jump_min_offset_m, config.gps.jump_max_offset_m = 1.0, 2.5
    config.seed += 31
    for action in ("brake", "stop"):
        drive(config, "ensemble", 1, load_scenario("stretch:gps=jump@1/6-16"), tmp_path / action,
              models_dir=shipped_models(), progress=False, replay=False, max_time_s=14.0,
              selector_config=SelectorConfig(monitors=MonitorConfig(
                  departure_grip_fraction=0.7, departure_grip_action=action)))
        log = np.load(tmp_path / action / "log.npz")
        too_fast, selected = log["too_fast"][:-1, 0] > 0.5, log["selected"][:-1, 0]
        assert too_fast.any(), action
        if action == "brake":
            assert np.all(selected[too_fast] >= 0)  # A learner drives, with its steering,
            steering = np.choose(selected.astype(int).clip(0), [
                log[f"{learner}_control"][:-1, 0] for learner in LEARNERS])
            np.testing.assert_array_equal(log["control"][:-1][too_fast, 0], steering[too_fast])
            np.testing.assert_array_less(log["control"][:-1][too_fast, 1], -0.5 + 1e-9)  # braking.
        else:
            assert np.all(selected[too_fast] == FAIL_SAFE)
        assert np.abs(log["frenet"][:, 1]).max() < config.track.width_m / 2


@pytest.mark.parametrize("flag, expected", [([], True), (["--density-variance", "off"], False),
                                            (["--density-variance", "on"], True)])
def test_drive_density_variance_flag_sets_the_config(tiny_models, tmp_path, monkeypatch, flag,
                                                     expected):
    import ebnn_drake.run
    seen = {}

    def fake_drive(config, *args, **kwargs):
        seen["config"] = config
        return {"laps_completed": 1, "crashed": False, "mean_speed_mps": 5.0,
                "rms_lateral_error_m": 0.0, "realtime_factor": 1.0}

    monkeypatch.setattr(ebnn_drake.run, "drive", fake_drive)
    assert main([*drive_args(tiny_models, tmp_path, "ensemble"), *flag]) == 0
    assert seen["config"].density_variance is expected
