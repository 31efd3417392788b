"""A learner's fail-safe threshold, calibrated from its predictive variance on held-out clean
frames and stored beside its weights as ``calibration.json``; and the offline check of how its
variance sees every fault type on those frames (``sensitivity``, ``ebnn-drake sensitivity``).

The threshold of each way of ranking (SelectorConfig.rank_by: steer, throttle or their sum)
is the FAIL_SAFE_QUANTILE quantile of that variance over the held-out laps of the learner's
training data (clean frames only: learners never see faults). The ensemble stops when every
learner is above its own threshold (MinVarianceSelector). ``train`` writes the file;
``ebnn-drake calibrate --models DIR --data DATA`` writes it for learners trained before.
"""

from pathlib import Path

import numpy as np
import torch

from ebnn_drake.config import ConfigError
from ebnn_drake.files import read_json, shown, write_json

CALIBRATION = "calibration.json"
# Chosen before any fault was driven: a clean learner is above it on 1 tick in 1000.
FAIL_SAFE_QUANTILE = 0.999


def calibration(variance, source):
    """The calibration.json dict from held-out clean variances (frames, 2)."""
    variance = np.asarray(variance, dtype=float)
    columns = {"steer": variance[:, 0], "throttle": variance[:, 1], "sum": variance.sum(1)}
    return {"quantile": FAIL_SAFE_QUANTILE, "frames": len(variance), "source": source,
            "fail_safe_variance": {k: float(np.quantile(v, FAIL_SAFE_QUANTILE))
                                   for k, v in columns.items()},
            "clean_median": {k: float(np.median(v)) for k, v in columns.items()}}


def fail_safe_thresholds(directories, rank_by):
    """{learner: threshold} from ``directories`` ({learner: its directory}); a learner without
    a calibration.json is a ConfigError that says how to make one."""
    thresholds = {}
    for learner, directory in directories.items():
        record = read_json(Path(directory) / CALIBRATION)
        if record is None:
            raise ConfigError(
                f"{directory} has no {CALIBRATION}, so the ensemble's fail-safe has no "
                f"threshold for the {learner} learner: run `ebnn-drake calibrate --models "
                f"{Path(directory).parent} --data DATASET` (the dataset it was trained on), "
                "or drive with --fail-safe off (selector fail_safe: off)")
        thresholds[learner] = record["fail_safe_variance"][rank_by]
    return thresholds


def calibrate(models_dir, dataset_dir, learners, n_mc=10, seed=0):
    """Writes ``models_dir/<learner>/calibration.json`` for each learner from the held-out
    laps of ``dataset_dir`` (the split its training used); returns {learner: record}."""
    from ebnn_drake.learning.density import FeatureDensity
    from ebnn_drake.learning.inference import mc_predict_batch

    records = {}
    for learner, (model, frames, laps, train_frames, directory) in _held_out(
            models_dir, dataset_dir, learners).items():
        torch.manual_seed(seed)
        variance = mc_predict_batch(model, frames, n_mc).variance
        laps = np.unique(laps).tolist()
        records[learner] = calibration(variance, f"{len(laps)} held-out laps {laps} of "
                                       f"{shown(dataset_dir)}")
        write_json(directory / CALIBRATION, records[learner])
        FeatureDensity.fit(model, train_frames, frames, seed).save(directory)
    return records


def sensitivity(models_dir, dataset_dir, learners, laps=2, seed=0, severity=None):
    """{learner: evaluate.fault_sensitivity on the first ``laps`` of its held-out laps, with
    its feature density where it has one}. The faults' severities are the dataset's run
    config's, or those of ``severity`` (a Config: its ``gps`` and ``cameras``)."""
    from dataclasses import asdict

    from ebnn_drake.learning.dataset import open_dataset
    from ebnn_drake.learning.density import FeatureDensity
    from ebnn_drake.learning.evaluate import fault_sensitivity

    run_config = open_dataset(dataset_dir).config or {}
    if severity is not None:
        run_config = {**run_config, "gps": asdict(severity.gps)}
    result = {}
    for learner, (model, frames, frame_laps, _, directory) in _held_out(
            models_dir, dataset_dir, learners).items():
        keep = np.isin(frame_laps, np.unique(frame_laps)[:laps])
        torch.manual_seed(seed)
        result[learner] = fault_sensitivity(model, learner, frames[keep], frame_laps[keep],
                                            run_config, np.random.default_rng(seed),
                                            density=FeatureDensity.load(directory),
                                            camera_config=severity and severity.cameras)
    return result


def _held_out(models_dir, dataset_dir, learners):
    """{learner: (model, held-out frames, their laps, training frames, its directory)}: the
    frames its training held out of ``dataset_dir`` and those it trained on."""
    from ebnn_drake.learning.checkpoint import (
        learner_directories,
        load_checkpoint,
        model_from_checkpoint,
    )
    from ebnn_drake.learning.dataset import open_dataset
    from ebnn_drake.learning.train import held_out_frames

    dataset = open_dataset(dataset_dir)
    out = {}
    for learner, directory in learner_directories(models_dir, learners).items():
        path = directory / "checkpoint.pt"
        state = load_checkpoint(path)
        model = model_from_checkpoint(state, path).requires_grad_(False)
        val_fraction = state.get("train_config", {}).get("val_fraction", 0.1)
        out[learner] = (model, *held_out_frames(dataset, learner, val_fraction, model.readings,
                                                model.track_input),
                        directory)
    return out
