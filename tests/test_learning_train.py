import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from ebnn_drake.config import Config
from ebnn_drake.learning.checkpoint import (
    CheckpointError,
    checkpoint_sensor,
    load_checkpoint,
    load_models,
    load_policy,
    save_checkpoint,
)
from ebnn_drake.learning.dataset import FRAME_KEYS, DatasetWriter, write_shard
from ebnn_drake.learning.inference import mc_predict_batch
from ebnn_drake.learning.models import build_model, model_spec
from ebnn_drake.learning.train import CHECKPOINT, split_by_lap, train
from ebnn_drake.track import OvalTrack

FRAMES_PER_LAP = 12


def write_tiny_dataset(directory, episodes=2, laps=3, tracks=None):
    """A dataset with the real on-disk format: frames spread along the track, the label a
    smooth function of the state; with ``tracks`` (a TrackConfig per episode) each episode on
    its own oval, as ``collect --random-track`` records it."""
    settings = {"config": dataclasses.asdict(Config())}
    if tracks:
        settings["random_track"] = [1.0] * 6  # Any bounds: only their presence matters.
    writer = DatasetWriter(directory, settings)
    rng = np.random.default_rng(0)
    n = laps * FRAMES_PER_LAP
    for episode in range(episodes):
        track = OvalTrack(tracks[episode] if tracks else None)
        info = {"track": dataclasses.asdict(track.config)} if tracks else {}
        s = np.linspace(0, laps * track.lap_length, n, endpoint=False)
        xy = track.point(s, rng.normal(0, 0.3, n))
        state = np.zeros((n, 7), np.float32)
        state[:, :2], state[:, 2], state[:, 4] = xy, track.tangent_angle(s), 5.0
        label = np.stack([np.tanh(track.curvature(s) * 2), np.full(n, 0.3)], 1)
        arrays = {key: np.zeros(n) for key in FRAME_KEYS}
        arrays.update(
            time=np.arange(n) * 0.05, lap=episode * laps + np.arange(n) // FRAMES_PER_LAP,
            episode=np.full(n, episode), gps=state, state=state, label=label.astype(np.float32),
            executed=label.astype(np.float32),
            left=rng.integers(0, 256, (n, 64, 128, 3), dtype=np.uint8),
            right=rng.integers(0, 256, (n, 64, 128, 3), dtype=np.uint8))
        writer.record(write_shard(directory, episode, arrays, laps=laps, **info))
    return directory


@pytest.fixture(scope="module")
def dataset_dir(tmp_path_factory):
    return write_tiny_dataset(tmp_path_factory.mktemp("data"))


def test_a_gps_net_trained_on_many_ovals_reads_the_track(tmp_path):
    """On data from more than one oval the GPS net reads each frame's oval as an input, and
    its jump check moves each fix off its own oval."""
    from ebnn_drake.config import GpsConfig, TrackConfig
    from ebnn_drake.learning.evaluate import gps_jump
    tracks = [TrackConfig(10.0, 4.5, 3.0), TrackConfig(22.0, 8.0, 2.5)]
    data = write_tiny_dataset(tmp_path / "data", tracks=tracks)
    metrics = run(data, tmp_path / "gps")
    model = load_policy(tmp_path / "gps" / CHECKPOINT)
    assert model.track_input and model.input_shape == (10,)
    assert np.isfinite(metrics["variance_ratio"]["ratio"])
    rows = np.array([[0.0, -4.5, 0, 0, 5, 0, 0, 10.0, 4.5, 3.0],
                     [0.0, -8.0, 0, 0, 5, 0, 0, 22.0, 8.0, 2.5]] * 20)
    jumped = gps_jump(rows, None, GpsConfig(), np.random.default_rng(0))
    for row in jumped:
        track = OvalTrack(TrackConfig(*row[7:]))
        assert abs(track.frenet(row[:7])[1]) > track.half_width
    assert np.array_equal(jumped[:, 2:], rows[:, 2:])


def run(dataset_dir, out, learner="gps", epochs=2, **options):
    return train(dataset_dir, learner, "tiny", out, epochs=epochs, batch_size=16, lr=1e-3,
                 seed=3, val_fraction=0.34, progress=False, check_frames=20, **options)


def test_split_holds_out_whole_laps():
    laps = np.repeat(np.arange(9), 5)
    train_mask, val_mask, val_laps, _ = split_by_lap(laps, 1 / 3)
    assert len(val_laps) == 3 and split_by_lap(laps, 1 / 3)[2] == val_laps
    assert set(laps[val_mask]) == set(val_laps) and not set(laps[train_mask]) & set(val_laps)


def test_resumed_training_matches_an_uninterrupted_run(dataset_dir, tmp_path):
    straight = run(dataset_dir, tmp_path / "straight")
    run(dataset_dir, tmp_path / "resumed", epochs=1)  # "Killed" after one epoch...
    resumed = run(dataset_dir, tmp_path / "resumed")  # ...and run again for two.
    assert resumed["epochs"] == straight["epochs"] == 2
    a = load_checkpoint(tmp_path / "straight" / CHECKPOINT)
    b = load_checkpoint(tmp_path / "resumed" / CHECKPOINT)
    assert all(torch.equal(a["model"][k], b["model"][k]) for k in a["model"])
    assert b["sensor"] == "gps"
    metrics = json.loads((tmp_path / "resumed" / "metrics.json").read_text())
    model = load_policy(tmp_path / "resumed" / CHECKPOINT)
    assert metrics["parameter_count"] == sum(p.numel() for p in model.parameters())
    assert len(metrics["dropout_p"]) == 3 and all(0 < p < 1 for p in metrics["dropout_p"])
    for output in ("steer", "throttle"):
        assert 0 <= metrics["within_1sigma"][output] <= metrics["within_2sigma"][output] <= 1
        assert metrics["val_rmse"][output] > 0 and np.isfinite(metrics["val_nll"][output])
    assert metrics["samples_per_s"] == pytest.approx(
        2 * metrics["train_frames"] / metrics["train_seconds"])
    assert metrics["train_frames"] + metrics["val_frames"] == 2 * 3 * FRAMES_PER_LAP
    assert len(metrics["val_laps"]) == 2  # Of 6 laps, whole laps held out (val_fraction 0.34).
    ratio = metrics["variance_ratio"]
    assert ratio["fault"] == "gps_jump" and ratio["frames"] == 20
    assert ratio["ratio"] == pytest.approx(
        ratio["variance"]["fault_median"] / ratio["variance"]["clean_median"])
    assert (tmp_path / "resumed" / "loss.png").stat().st_size > 0
    with pytest.raises(CheckpointError, match="other settings"):
        train(dataset_dir, "gps", "tiny", tmp_path / "resumed", epochs=3, batch_size=8,
              seed=3, val_fraction=0.34, progress=False)


def test_camera_learner_trains_and_reports_the_bar_check(dataset_dir, tmp_path):
    metrics = run(dataset_dir, tmp_path / "left", learner="left", epochs=1)
    assert metrics["variance_ratio"]["fault"] == "gray_bars"
    assert np.isfinite(metrics["variance_ratio"]["ratio"])
    assert metrics["val_frames"] > 0 and metrics["train_frames"] > metrics["val_frames"]


def test_checkpoint_round_trip_and_errors(tmp_path):
    spec = model_spec("gps", "tiny")
    model = build_model(spec)
    path = tmp_path / "model.pt"
    save_checkpoint(path, model, spec, "gps", epoch=1)
    loaded = load_policy(path)
    assert all(torch.equal(v, loaded.state_dict()[k]) for k, v in model.state_dict().items())
    with pytest.raises(CheckpointError, match="architecture"):
        load_checkpoint(path, model_spec("left", "tiny"))
    path.write_bytes(path.read_bytes()[:200])
    with pytest.raises(CheckpointError, match="model.pt.*corrupt"):
        load_policy(path)
    with pytest.raises(CheckpointError, match="no checkpoint"):
        load_policy(tmp_path / "missing.pt")


def test_prediction_metrics_on_known_errors():
    from ebnn_drake.learning.evaluate import prediction_metrics
    from ebnn_drake.learning.inference import Prediction
    mean = np.array([[0.5, 0.15], [-0.5, 0.15], [1.5, 0.15], [-1.5, 0.15]])
    variance = np.array([[1.0, 0.01]] * 4)
    metrics = prediction_metrics(Prediction(mean, variance, variance / 2, variance / 2),
                                 np.zeros((4, 2)))
    assert metrics["val_rmse"]["steer"] == pytest.approx(np.sqrt(1.25))
    assert metrics["val_rmse"]["throttle"] == pytest.approx(0.15)
    assert metrics["within_1sigma"] == {"steer": 0.5, "throttle": 0.0}  # Throttle: z = 1.5.
    assert metrics["within_2sigma"] == {"steer": 1.0, "throttle": 1.0}
    assert metrics["val_nll"]["steer"] == pytest.approx(0.5 * np.log(2 * np.pi) + 0.5 * 1.25)


def test_a_checkpoint_records_its_sensor_and_loads_only_for_it(tmp_path):
    for learner in ("gps", "left"):
        spec = model_spec(learner, "tiny")
        save_checkpoint(tmp_path / learner / CHECKPOINT, build_model(spec), spec, learner,
                        epoch=1)
        assert load_checkpoint(tmp_path / learner / CHECKPOINT)["sensor"] == learner
    with pytest.raises(ValueError, match="camera network cannot be trained on sensor 'gps'"):
        save_checkpoint(tmp_path / "x.pt", build_model(spec), spec, "gps", epoch=1)
    load_models(tmp_path, ["gps", "left"])
    with pytest.raises(CheckpointError, match="gps/checkpoint.pt holds the gps learner, not "
                                              "the right learner"):
        load_models({"right": tmp_path / "gps"}, ["right"])
    with pytest.raises(CheckpointError, match="holds the left learner, not the right"):
        load_models({"right": tmp_path / "left"}, ["right"])


def test_an_old_checkpoint_tells_gps_from_camera_but_not_the_side(tmp_path):
    for learner in ("gps", "left"):
        spec = model_spec(learner, "tiny")
        path = tmp_path / f"{learner}.pt"
        save_checkpoint(path, build_model(spec), spec, learner, epoch=1)
        state = torch.load(path, weights_only=True)
        del state["sensor"]  # As written before checkpoints recorded it.
        torch.save(state, path)
        assert checkpoint_sensor(load_checkpoint(path)) == ("gps" if learner == "gps" else None)
    load_policy(tmp_path / "gps.pt", "gps")
    load_policy(tmp_path / "left.pt", "left")
    load_policy(tmp_path / "left.pt", "right")  # Either camera: the side was not recorded.
    with pytest.raises(CheckpointError, match="holds a camera learner, not the gps learner"):
        load_policy(tmp_path / "left.pt", "gps")
    with pytest.raises(CheckpointError, match="holds the gps learner, not the left learner"):
        load_policy(tmp_path / "gps.pt", "left")


def test_cosine_learning_rate_runs_from_lr_to_the_final_fraction():
    from ebnn_drake.learning.train import TrainConfig, epoch_lr
    cfg = TrainConfig(epochs=11, lr=1e-3, lr_final_fraction=0.1)
    rates = [epoch_lr(cfg, e) for e in range(cfg.epochs)]
    assert rates[0] == pytest.approx(1e-3) and rates[-1] == pytest.approx(1e-4)
    assert rates[5] == pytest.approx(0.55e-3) and all(np.diff(rates) < 0)


ABLATIONS = {"fixed_p": 0.2, "log_var_bounds": [-5.0, 1.0], "ensemble_members": 2,
             "readings": 2}


@pytest.mark.parametrize("option", sorted(ABLATIONS))
def test_ablation_options_train_into_the_spec(dataset_dir, tmp_path, option):
    out = tmp_path / option
    metrics = run(dataset_dir, out, epochs=1, **{option: ABLATIONS[option]})
    assert metrics["spec"][option] == ABLATIONS[option]
    assert metrics["train_config"][option] == ABLATIONS[option]
    state = load_checkpoint(out / CHECKPOINT)
    assert state["spec"] == metrics["spec"]
    if option == "fixed_p":  # Not trained, and not in the optimizer.
        assert metrics["dropout_p"] == pytest.approx([0.2] * 3)
        assert len(state["optimizer"]["param_groups"][0]["params"]) == 6  # 3 weights + 3 biases.
    load_policy(out / CHECKPOINT)


@pytest.mark.parametrize("learner, options", [
    ("gps", {"fixed_p": 0.2}), ("gps", {"log_var_bounds": [1.0, 3.0]}),
    ("gps", {"ensemble_members": 3}), ("left", {"ensemble_members": 2, "fixed_p": 0}),
    ("gps", {"readings": 2}), ("right", {"readings": 2})])
def test_checkpoint_round_trip_of_each_ablation_predicts_the_same(tmp_path, learner, options):
    torch.manual_seed(0)
    spec = model_spec(learner, "tiny", **options)
    model = build_model(spec)
    save_checkpoint(tmp_path / "model.pt", model, spec, learner, epoch=1)
    loaded = load_policy(tmp_path / "model.pt")
    rng = np.random.default_rng(0)
    x = (rng.normal(size=(3, *model.input_shape)).astype(np.float32) if learner == "gps"
         else rng.integers(0, 256, (2, *model.input_shape), dtype=np.uint8))
    predictions = []
    for m in (model, loaded):
        torch.manual_seed(5)
        predictions.append(mc_predict_batch(m, x, n_mc=6))
    assert np.array_equal(predictions[0].mean, predictions[1].mean)
    assert np.array_equal(predictions[0].variance, predictions[1].variance)


def test_resuming_a_run_saved_before_the_ablation_options_existed(dataset_dir, tmp_path):
    out = tmp_path / "old"
    run(dataset_dir, out, epochs=1)
    path = out / CHECKPOINT
    state = torch.load(path, weights_only=True)
    for key in ABLATIONS:
        assert key not in state["spec"]  # A default spec is as before.
        del state["train_config"][key]
    torch.save(state, path)
    assert run(dataset_dir, out)["epochs"] == 2
    with pytest.raises(CheckpointError):
        run(dataset_dir, out, epochs=3, fixed_p=0.1)


def test_train_rejects_n_mc_not_a_multiple_of_the_ensemble(dataset_dir, tmp_path):
    with pytest.raises(ValueError, match="multiple of ensemble_members"):
        run(dataset_dir, tmp_path / "e", ensemble_members=3)


def test_training_writes_the_fail_safe_calibration_and_calibrate_recomputes_it(
        dataset_dir, tmp_path):
    from ebnn_drake.learning.calibration import CALIBRATION, FAIL_SAFE_QUANTILE, calibrate
    from ebnn_drake.learning.density import DENSITY
    run(dataset_dir, tmp_path / "gps")
    written = json.loads((tmp_path / "gps" / CALIBRATION).read_text())
    assert (tmp_path / "gps" / DENSITY).exists()
    assert written["quantile"] == FAIL_SAFE_QUANTILE and written["frames"] == 2 * FRAMES_PER_LAP
    thresholds = written["fail_safe_variance"]
    assert 0 < written["clean_median"]["steer"] <= thresholds["steer"] < thresholds["sum"]
    # Recomputed from the held-out laps of the same dataset: the same frames, other masks.
    again = calibrate(tmp_path, dataset_dir, ["gps"])["gps"]
    assert again["frames"] == written["frames"]
    assert again["fail_safe_variance"]["steer"] == pytest.approx(thresholds["steer"], rel=0.5)


def test_sensitivity_covers_every_fault_of_each_sensor(dataset_dir, tmp_path, capsys):
    from ebnn_drake.cli import main
    from ebnn_drake.faults import CameraFault, GpsFault
    for learner in ("gps", "left", "right"):
        run(dataset_dir, tmp_path / learner, learner=learner, epochs=1)
    out = tmp_path / "sensitivity.json"
    assert main(["sensitivity", "--models", str(tmp_path), "--data", str(dataset_dir),
                 "--laps", "2", "--out", str(out)]) == 0
    result = json.loads(out.read_text())
    names = lambda faults: {f.name.lower() for f in faults if f.value}
    assert set(result["gps"]) == names(GpsFault)
    assert set(result["left"]) == set(result["right"]) == names(CameraFault)
    assert result["gps"]["dropout"]["auroc"]["variance"] == 1.0  # NaN: the largest score.
    assert result["gps"]["dropout"]["auroc"]["density"] == 1.0  # Trained: with a density.
    # Stale readings: only frames with one STALE_TICKS (10) earlier in the same lap (12 each).
    assert result["gps"]["freeze"]["frames"] == 2 * (FRAMES_PER_LAP - 10)
    assert result["left"]["blackout"]["frames"] == 2 * FRAMES_PER_LAP
    assert "| left | blackout |" in capsys.readouterr().out
    # The variance as BnnPolicy outputs it, with the density's out-of-distribution term.
    assert result["gps"]["dropout"]["auroc"]["variance_with_density"] == 1.0
    # Another severity from a run config: a 3-pixel blur blurs less than the default 9.
    mild = tmp_path / "mild.yaml"
    mild.write_text("cameras: {blur_kernel_px: 3}\n")
    assert main(["sensitivity", "--models", str(tmp_path), "--data", str(dataset_dir),
                 "--learner", "left", "--laps", "2", "--config", str(mild),
                 "--out", str(out)]) == 0
    milder = json.loads(out.read_text())["left"]
    assert milder["blur"]["median_ratio"]["density"] < result["left"]["blur"]["median_ratio"][
        "density"]
    assert milder["blackout"] == result["left"]["blackout"]  # Its severity is not in question.


def test_a_device_without_cuda_is_a_clear_error_before_any_work(dataset_dir, tmp_path,
                                                               monkeypatch):
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    with pytest.raises(ValueError, match="sees no CUDA device.*--device cpu"):
        train(dataset_dir, "gps", "tiny", tmp_path / "m", epochs=1, device="cuda")
    assert not (tmp_path / "m").exists()


def test_the_learning_package_and_its_benchmark_import_without_drake():
    """learning/ and benchmarks/learning.py run where only torch is installed (a GPU box)."""
    blocker = (
        "import sys, importlib.abc, runpy\n"
        "class Block(importlib.abc.MetaPathFinder):\n"
        "    def find_spec(self, name, path, target=None):\n"
        "        if name.split('.')[0] == 'pydrake': raise ImportError(name)\n"
        "sys.meta_path.insert(0, Block())\n"
        "import ebnn_drake.learning.train, ebnn_drake.learning.onnx_inference\n"
        "import ebnn_drake.learning.density, ebnn_drake.learning.evaluate\n"
        "runpy.run_path('benchmarks/learning.py', run_name='imported')\n")
    root = Path(__file__).parent.parent
    done = subprocess.run([sys.executable, "-c", blocker], cwd=root, capture_output=True, check=False,
                          text=True)
    assert done.returncode == 0, done.stderr[-2000:]
