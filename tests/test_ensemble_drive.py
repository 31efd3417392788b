"""A short closed-loop ensemble run through the real path: checkpoints → BnnPolicy ×3 →
MinVarianceSelector → plant, with a fault window, the outputs it writes, and the errors a user
can hit with the learners' checkpoints."""

import json

import numpy as np
import pytest
from conftest import save_tiny_learner

from ebnn_drake.cli import main
from ebnn_drake.config import LEARNERS
from ebnn_drake.faults import FaultWindow, Scenario
from ebnn_drake.run import drive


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
