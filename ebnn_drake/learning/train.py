"""Batch imitation learning of one learner from a collected dataset, resumable.

``train(dataset_dir, "gps" | "left" | "right", profile, out_dir, ...)`` writes to ``out_dir``:
``checkpoint.pt`` (after every epoch, atomically), ``metrics.json``, ``loss.png`` and the
fail-safe threshold ``calibration.json`` (learning/calibration.py).
Rerunning with the same ``out_dir`` continues after the last completed epoch; an interrupted
epoch is redone from its start. Each epoch's shuffling and dropout masks come from a seed
derived from (seed, epoch), so a resumed run gives the same weights as an uninterrupted one
(on the same machine and thread count).

Validation holds out whole laps (a fixed random choice, the same for every learner).
"""

import dataclasses
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from ebnn_drake.config import LEARNERS
from ebnn_drake.files import shown, write_json
from ebnn_drake.learning.calibration import CALIBRATION, calibration
from ebnn_drake.learning.checkpoint import (
    CheckpointError,
    load_checkpoint,
    model_from_checkpoint,
    save_checkpoint,
)
from ebnn_drake.learning.concrete_dropout import dropout_probabilities
from ebnn_drake.learning.dataset import open_dataset, stack_history
from ebnn_drake.learning.density import FeatureDensity
from ebnn_drake.learning.evaluate import prediction_metrics, variance_ratio
from ebnn_drake.learning.inference import mc_predict_batch, set_threads, torch_device
from ebnn_drake.learning.loss import DEFAULT_LENGTH_SCALE, heteroscedastic_nll, training_loss
from ebnn_drake.learning.models import build_model, model_spec, parameter_count

CHECKPOINT = "checkpoint.pt"
# Per-learner training defaults (ebnn-drake train and reproduce): the GPS net is cheap per
# sample but slow to fit the expert off its line; the camera nets' validation NLL settles by
# 15 epochs (docs/design.md §8 has the measurements).
LEARNER_DEFAULTS = {"gps": {"epochs": 150, "batch_size": 256, "lr": 2e-3},
                    "left": {"epochs": 15}, "right": {"epochs": 15}}
VAL_SPLIT_SEED = 0


@dataclass
class TrainConfig:
    """Training settings; all but ``epochs`` must match to resume an output directory."""

    learner: str = "gps"
    profile: str = "cpu"
    epochs: int = 20
    batch_size: int = 64
    lr: float = 1e-3
    seed: int = 0
    val_fraction: float = 0.1
    length_scale: float = DEFAULT_LENGTH_SCALE
    n_mc: int = 10
    # Held-out frames used for the uncertainty check (a random subset; all if fewer).
    check_frames: int = 2000
    # GpsNet also gets track-relative features (lateral and heading error; see GpsNet).
    gps_track_features: bool = True
    # Floor of the learned dropout probability of every layer but the first (ConcreteDropout):
    # without it the hidden layers' p collapses and the epistemic variance with it
    # (docs/design.md §8).
    min_p: float = 0.05
    # The first layer sees the observation itself; its p does not collapse, and a floor there
    # drops GPS features in many samples and raises the clean variance (docs/design.md §8).
    input_min_p: float = 0.0
    # The learning rate follows a cosine from lr (first epoch) to lr * lr_final_fraction (last
    # epoch of ``epochs``; resuming with more epochs stretches the rest of the curve).
    lr_final_fraction: float = 0.05
    # Ablations (models.model_spec), all off by default. fixed_p: plain MC dropout at this p in
    # every layer (min_p and input_min_p then unused); log_var_bounds: [lo, hi] bounds of the
    # log-variance head; ensemble_members > 1: a deep ensemble of dropout-free nets (n_mc must
    # be a multiple of it).
    fixed_p: float | None = None
    log_var_bounds: list[float] | None = None
    ensemble_members: int = 1
    # Temporal context (models, docs/design.md §4): the learner reads its sensor's last
    # ``readings`` readings at once (1: the paper's one reading).
    readings: int = 1
    # The camera nets' width multiplier of VGG16's channels (None: the profile's, 1/16 in cpu).
    camera_width: float | None = None

    def __post_init__(self):
        if self.log_var_bounds is not None:  # A list, as it is saved and compared on resume.
            self.log_var_bounds = [float(b) for b in self.log_var_bounds]
        if self.n_mc % self.ensemble_members:
            raise ValueError(f"n_mc ({self.n_mc}) must be a multiple of ensemble_members "
                             f"({self.ensemble_members})")


def epoch_lr(cfg, epoch):
    """The learning rate of (0-based) ``epoch`` under TrainConfig's cosine schedule."""
    f = cfg.lr_final_fraction
    return cfg.lr * (f + (1.0 - f) * 0.5 * (1.0 + math.cos(math.pi * epoch / max(cfg.epochs - 1, 1))))


def split_by_lap(laps, val_fraction):
    """(train mask, val mask, held-out laps, rule): round(val_fraction * laps) whole laps held
    out, drawn at random with a fixed generator, so that every learner and seed validates on
    the same laps and a periodic dataset structure (e.g. recovery noise on every other
    episode) cannot bias the choice."""
    unique = np.unique(laps)
    if len(unique) < 2:
        raise ValueError(f"a lap-wise validation split needs at least 2 laps, got {len(unique)}")
    count = min(len(unique) - 1, max(1, round(val_fraction * len(unique))))
    val_laps = np.sort(np.random.default_rng(VAL_SPLIT_SEED).choice(unique, count, replace=False))
    val = np.isin(laps, val_laps)
    rule = (f"{count} of {len(unique)} laps drawn by default_rng({VAL_SPLIT_SEED}).choice "
            "(whole laps, by global lap index)")
    return ~val, val, val_laps.tolist(), rule


def _epoch_seed(seed, epoch):
    return seed * 1_000_003 + epoch


def _batch(array, index):
    return torch.from_numpy(np.ascontiguousarray(array[index]))


def train_step(model, optimizer, x, y, dataset_size, length_scale=DEFAULT_LENGTH_SCALE):
    """One Adam step on a batch (every member of a DeepEnsemble sees all of it); returns the
    LossTerms (detached floats are up to the caller)."""
    terms = training_loss(model, x, y, dataset_size, length_scale)
    optimizer.zero_grad(set_to_none=True)
    terms.total.backward()
    optimizer.step()
    return terms


def _val_nll(model, x, y, device, chunk=256):
    """Heteroscedastic NLL of one stochastic pass over the held-out frames."""
    total = 0.0
    with torch.inference_mode():
        for start in range(0, len(x), chunk):
            mean, log_var = model(_batch(x, slice(start, start + chunk)).to(device))
            target = _batch(y, slice(start, start + chunk)).to(device)
            total += float(heteroscedastic_nll(mean, log_var, target)) * len(target)
    return total / max(len(x), 1)


def reads_track(dataset, learner, cfg):
    """Whether the learner's net reads the track as an input (a GPS net with track features
    on data from many ovals, collect's ``random_track``)."""
    return (learner == "gps" and cfg.gps_track_features
            and bool(dataset.settings.get("random_track")))


def _load_data(dataset, learner, readings=1, track_input=False):
    """(inputs, labels, laps, frames dropped) of the frames whose ``readings`` last readings
    (dataset.stack_history, within an episode) are all clean and finite; with
    ``track_input`` each GPS fix followed by its oval's map (Dataset.track_maps)."""
    data = dataset.load([learner, "label", "lap", "episode", f"{learner}_fault_present"])
    if track_input:
        data[learner] = np.concatenate([data[learner], dataset.track_maps()], 1)
    bad = data[f"{learner}_fault_present"] != 0
    if learner == "gps":
        bad |= ~np.isfinite(data["gps"]).all(1)
    new = np.r_[True, data["episode"][1:] != data["episode"][:-1]]
    keep = ~stack_history(bad[:, None], new, readings).any(1)
    inputs = stack_history(data[learner], new, readings)
    return (inputs[keep], data["label"][keep].astype(np.float32), data["lap"][keep],
            int((~keep).sum()))


def held_out_frames(dataset, learner, val_fraction, readings=1, track_input=False):
    """(inputs, lap of each) of the clean validation frames ``train`` holds out, in time
    order within each lap, and the inputs of its training frames (each input its
    ``readings`` last readings, with its map for a track-input net)."""
    inputs, _, laps, _ = _load_data(dataset, learner, readings, track_input)
    train, val, _, _ = split_by_lap(laps, val_fraction)
    return inputs[val], laps[val], inputs[train]


def _plot_losses(history, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    epochs = [h["epoch"] for h in history]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(epochs, [h["train_nll"] for h in history], label="train NLL")
    ax.plot(epochs, [h["val_nll"] for h in history], label="val NLL (held-out laps)")
    ax.plot(epochs, [h["train_loss"] for h in history], "--", label="train NLL + regulariser")
    ax.set_xlabel("epoch")
    ax.set_ylabel("loss per sample")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def train(dataset_dir, learner="gps", profile="cpu", out_dir="runs/learner", epochs=20,
          batch_size=64, lr=1e-3, seed=0, val_fraction=0.1, progress=True, device="cpu",
          **options):
    """Trains (or resumes training) one learner; returns the metrics dict also written to
    ``out_dir/metrics.json``. ``dataset_dir`` may also be an opened Dataset. ``options`` are
    the other TrainConfig fields (length_scale, n_mc, check_frames, gps_track_features,
    min_p, input_min_p, lr_final_fraction, fixed_p, log_var_bounds, ensemble_members,
    readings).

    ``device`` ("cpu", "cuda", "cuda:1") runs the training steps there; the held-out
    metrics, calibration and density are computed on the CPU afterwards, and checkpoints
    load on either. A resumed run may change device (its dropout noise then comes from the
    other device's generator)."""
    if learner not in LEARNERS:
        raise ValueError(f"learner must be one of {LEARNERS}, got {learner!r}")
    device = torch_device(device)
    cfg = TrainConfig(learner, profile, epochs, batch_size, lr, seed, val_fraction, **options)
    set_threads()
    started = time.perf_counter()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    dataset = (open_dataset(dataset_dir) if isinstance(dataset_dir, (str, os.PathLike))
               else dataset_dir)
    track_input = reads_track(dataset, learner, cfg)
    inputs, labels, laps, dropped = _load_data(dataset, learner, cfg.readings, track_input)
    train_mask, val_mask, val_laps, rule = split_by_lap(laps, val_fraction)
    x_train, y_train = inputs[train_mask], labels[train_mask]
    x_val, y_val = inputs[val_mask], labels[val_mask]
    run_config = _run_config(dataset)
    track = "input" if track_input else (
        run_config.get("track", {}) if cfg.gps_track_features else None)
    image_shape = [*inputs.shape[1:-1], inputs.shape[-1] // cfg.readings]
    spec = model_spec(learner, profile, image_shape=image_shape, track=track,
                      min_p=cfg.min_p, input_min_p=cfg.input_min_p, fixed_p=cfg.fixed_p,
                      log_var_bounds=cfg.log_var_bounds, ensemble_members=cfg.ensemble_members,
                      readings=cfg.readings, camera_width=cfg.camera_width)

    model, optimizer, history, train_seconds = _start_or_resume(out / CHECKPOINT, spec, cfg,
                                                                x_train, device)
    epoch_bar = tqdm(total=epochs, initial=len(history), desc=f"{learner} epochs",
                     disable=not progress)
    for epoch in range(len(history), epochs):
        tick = time.perf_counter()
        terms = _train_epoch(model, optimizer, x_train, y_train, cfg, epoch, epoch_bar, device)
        train_seconds += time.perf_counter() - tick
        history.append({"epoch": epoch + 1, **terms,
                        "val_nll": _val_nll(model, x_val, y_val, device),
                        "dropout_p": dropout_probabilities(model),
                        "train_seconds": train_seconds})
        save_checkpoint(out / CHECKPOINT, model, spec, learner,
                        optimizer=optimizer.state_dict(), epoch=epoch + 1,
                        rng=torch.get_rng_state(),
                        train_config=dataclasses.asdict(cfg), history=history,
                        train_seconds=train_seconds)
        epoch_bar.update(1)
        epoch_bar.set_postfix(val_nll=f"{history[-1]['val_nll']:.3f}")
    epoch_bar.close()

    model.cpu()
    metrics, val_variance = _final_metrics(model, run_config, cfg, x_val, y_val, spec)
    write_json(out / CALIBRATION, calibration(
        val_variance, f"{len(val_laps)} held-out laps {val_laps} of {shown(dataset.directory)}"))
    FeatureDensity.fit(model, x_train, x_val, cfg.seed).save(out)
    samples = len(x_train) * len(history)
    metrics.update({
        "train_frames": len(x_train), "val_frames": len(x_val), "dropped_frames": dropped,
        "val_laps": val_laps, "val_split": rule, "epochs": len(history),
        "train_seconds": train_seconds, "samples_per_s": samples / max(train_seconds, 1e-9),
        "wall_time_s": time.perf_counter() - started,  # This call only (load, train, evaluate).
        "recovery_steer_std": sorted({s.get("recovery_steer_std") for s in
                                      dataset.manifest["shards"]} - {None}),
        "train_config": dataclasses.asdict(cfg), "history": history})
    write_json(out / "metrics.json", metrics)
    _plot_losses(history, out / "loss.png")
    return metrics


def _start_or_resume(path, spec, cfg, x_train, device):
    """(model on ``device``, optimizer, history, train seconds) from the checkpoint at
    ``path`` if there is one (it must match ``spec`` and ``cfg``), else a new model
    normalised on ``x_train``."""
    if not path.exists():
        torch.manual_seed(cfg.seed)
        model = build_model(spec)
        model.set_normalization(x_train)
        model.to(device)
        return model, torch.optim.Adam(model.parameters(), lr=cfg.lr), [], 0.0
    state = load_checkpoint(path, spec)
    _check_resumable(path, state["train_config"], cfg)
    model = model_from_checkpoint(state, path).to(device)
    optimizer = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    optimizer.load_state_dict(state["optimizer"])
    torch.set_rng_state(state["rng"])
    return model, optimizer, state["history"], state["train_seconds"]


def _train_epoch(model, optimizer, x, y, cfg, epoch, bar, device):
    """One pass over the training frames in an order seeded by (seed, epoch); returns the
    sample-weighted mean loss terms."""
    torch.manual_seed(_epoch_seed(cfg.seed, epoch))
    for group in optimizer.param_groups:
        group["lr"] = epoch_lr(cfg, epoch)
    order = torch.randperm(len(x)).numpy()
    sums = np.zeros(3)
    batches = range(0, len(x), cfg.batch_size)
    for start in tqdm(batches, desc=f"epoch {epoch + 1}", leave=False, disable=bar.disable):
        index = np.sort(order[start:start + cfg.batch_size])  # Sorted: faster uint8 gathers.
        terms = train_step(model, optimizer, _batch(x, index).to(device),
                           _batch(y, index).to(device), len(x), cfg.length_scale)
        values = [terms.total.item(), terms.nll.item(), terms.regularizer.item()]
        sums += len(index) * np.array(values)
        bar.set_postfix(loss=f"{values[0]:.3f}")
    mean = (sums / len(x)).tolist()  # Python floats: checkpoints load with weights_only.
    return {"train_loss": mean[0], "train_nll": mean[1], "regularizer": mean[2]}


def _check_resumable(path, saved, cfg):
    # A setting missing from an older checkpoint's train_config had its (current) default.
    saved = {**dataclasses.asdict(TrainConfig()), **saved}
    new = dataclasses.asdict(cfg)
    changed = {k: (saved[k], v) for k, v in new.items() if k != "epochs" and saved[k] != v}
    if changed:
        raise CheckpointError(
            f"{path} was trained with other settings ({changed}); use another out_dir, or "
            "the same settings to resume it")


def _run_config(dataset):
    """The run Config (dict) the dataset was collected with; {} if it does not say."""
    return getattr(dataset, "config", None) or dataset.manifest.get("config", {})


def _final_metrics(model, run_config, cfg, x_val, y_val, spec):
    """Held-out metrics and the fault/clean steering-variance ratio (seeded)."""
    torch.manual_seed(_epoch_seed(cfg.seed, 10_000))
    rng = np.random.default_rng([cfg.seed, 7])
    prediction = mc_predict_batch(model, x_val, cfg.n_mc)
    check = rng.permutation(len(x_val))[:cfg.check_frames]
    ratio = variance_ratio(model, cfg.learner, x_val[check], run_config, rng, cfg.n_mc,
                           clean=prediction[check])
    return {"learner": cfg.learner, "profile": cfg.profile, "spec": spec,
            "parameter_count": parameter_count(model), **prediction_metrics(prediction, y_val),
            "dropout_p": dropout_probabilities(model), "variance_ratio": ratio}, \
        prediction.variance
