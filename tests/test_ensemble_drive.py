"""A short closed-loop ensemble run through the real path: checkpoints → BnnPolicy ×3 →
MinVarianceSelector → plant, with a fault window, and the outputs it writes."""

import json

import numpy as np
import pytest
import torch

from ebnn_drake.cli import main
from ebnn_drake.config import Config, TrackConfig
from ebnn_drake.faults import FaultWindow, Scenario
from ebnn_drake.learning.checkpoint import save_checkpoint
from ebnn_drake.learning.models import build_model, model_spec
from ebnn_drake.run import drive

SMALL = Config(track=TrackConfig(6.0, 5.0, 3.0))


@pytest.fixture(scope="module")
def models_dir(tmp_path_factory):
    """Untrained tiny learners: they do not drive well, but run the whole path."""
    out = tmp_path_factory.mktemp("models")
    torch.manual_seed(0)
    for learner in ("gps", "left", "right"):
        spec = model_spec(learner, "tiny")
        save_checkpoint(out / learner / "checkpoint.pt", build_model(spec), spec, learner,
                        epoch=0)
    return out


def test_ensemble_run_logs_usage_and_variances(models_dir, tmp_path):
    scenario = Scenario("gps_now", 1, [FaultWindow("gps", "dropout", 0.0, 0.5, "seconds", 1.0)])
    summary = drive(SMALL, "ensemble", 1, scenario, tmp_path, models_dir=models_dir,
                    progress=False, replay=False, max_time_s=3.0)
    overall = summary["usage"]["overall"]
    assert sum(v for v in overall.values()) == pytest.approx(100.0, abs=0.1)
    assert summary["switches"] >= 0 and summary["usage"]["blocks"]
    log = np.load(tmp_path / "log.npz")
    dropout_ticks = log["gps_fault_present"][:-1, 0] > 0
    assert dropout_ticks.any()
    assert np.all(log["selected"][:-1, 0][dropout_ticks] != 0)  # NaN GPS: never selected.
    np.testing.assert_allclose(log["left_variance"], log["left_epistemic"]
                               + log["left_aleatoric"], rtol=1e-5)
    for name in ("trajectory.png", "variance.png", "summary.json"):
        assert (tmp_path / name).stat().st_size > 0
    assert json.loads((tmp_path / "summary.json").read_text())["controller"] == "ensemble"


def test_missing_or_corrupt_checkpoint_is_exit_2(models_dir, tmp_path, capsys):
    assert main(["drive", "--controller", "gps", "--models", str(tmp_path), "--out",
                 str(tmp_path / "o")]) == 2
    assert "no checkpoint" in capsys.readouterr().err
    (tmp_path / "gps").mkdir()
    (tmp_path / "gps" / "checkpoint.pt").write_bytes(b"not a checkpoint")
    assert main(["drive", "--controller", "gps", "--models", str(tmp_path), "--out",
                 str(tmp_path / "o")]) == 2
    assert "corrupt" in capsys.readouterr().err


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
