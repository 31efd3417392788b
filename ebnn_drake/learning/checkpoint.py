"""Atomic training checkpoints and loading trained learners.

A checkpoint is one ``torch.save`` dict: ``version``, ``spec`` (architecture, see
models.model_spec), ``sensor`` (the one the learner was trained on: "gps", "left" or "right";
see :func:`checkpoint_sensor` for checkpoints written before it was recorded), ``model`` (state dict; it includes the input-normalisation buffers, also
copied to ``normalization`` for inspection), ``optimizer``, ``epoch`` (completed epochs),
``rng`` (torch RNG state), ``train_config``, ``history`` (per-epoch metrics so far) and
``train_seconds``. It is written to a temporary file and renamed over the old one, so a crash
leaves either the previous or the new checkpoint, never a torn one.
"""

import os
import pickle
from pathlib import Path

import torch

from ebnn_drake.config import LEARNERS, ConfigError
from ebnn_drake.learning.models import build_model

VERSION = 1
REQUIRED = ("version", "spec", "model", "epoch")


class CheckpointError(RuntimeError):
    """A checkpoint is missing, corrupt or for another architecture; the message names the
    file and what to do."""


def normalization_of(model):
    """The model's normalisation buffers as {name: list}."""
    return {name: buf.flatten().tolist() for name, buf in model.named_buffers()}


def save_checkpoint(path, model, spec, sensor, **state):
    """Writes ``model`` (with its spec and the ``sensor`` it was trained on) and the extra
    ``state`` entries to ``path`` atomically."""
    if sensor not in LEARNERS or (sensor == "gps") != (spec["kind"] == "gps"):
        raise ValueError(f"a {spec['kind']} network cannot be trained on sensor {sensor!r}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    torch.save({"version": VERSION, "spec": spec, "sensor": sensor,
                "model": model.state_dict(), "normalization": normalization_of(model),
                **state}, tmp)
    os.replace(tmp, path)


def load_checkpoint(path, expected_spec=None):
    """The checkpoint dict at ``path``; raises CheckpointError if it is missing, unreadable,
    incomplete, or (given ``expected_spec``) for another architecture."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"no checkpoint at {path}; train one first "
                              "(ebnn_drake.learning.train.train) or pass the right path")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except (RuntimeError, EOFError, OSError, ValueError, pickle.UnpicklingError) as e:
        raise CheckpointError(f"checkpoint {path} is corrupt or truncated ({type(e).__name__}: "
                              f"{e}); delete it to retrain, or restore a good copy") from None
    missing = [key for key in REQUIRED if not isinstance(state, dict) or key not in state]
    if missing or state["version"] != VERSION:
        raise CheckpointError(f"checkpoint {path} is not a version-{VERSION} ebnn_drake "
                              f"checkpoint (missing {missing}); delete it to retrain")
    if expected_spec is not None and state["spec"] != expected_spec:
        raise CheckpointError(f"checkpoint {path} holds architecture {state['spec']}, but "
                              f"{expected_spec} was asked for; use another output directory "
                              "or the matching learner/profile")
    return state


def model_from_checkpoint(state, path="checkpoint"):
    """A model built from a checkpoint dict's spec with its weights loaded."""
    model = build_model(state["spec"])
    try:
        model.load_state_dict(state["model"])
    except RuntimeError as e:
        raise CheckpointError(f"{path}: weights do not fit architecture {state['spec']}: "
                              f"{' '.join(str(e).split())[:300]}") from None
    return model


def checkpoint_sensor(state):
    """The sensor a checkpoint dict was trained on. Checkpoints written before it was recorded
    tell only their network's kind: "gps" for a GPS network, None for a camera network (the
    left and right cameras' networks share one architecture, so which side is unknown)."""
    return state.get("sensor") or ("gps" if state["spec"]["kind"] == "gps" else None)


def check_sensor(state, sensor, path="checkpoint"):
    """Raises CheckpointError unless the checkpoint dict can drive from ``sensor``."""
    trained = checkpoint_sensor(state)
    if trained is None and sensor != "gps":
        return  # A camera network of an old checkpoint: either side.
    if trained != sensor:
        held = "a camera learner" if trained is None else f"the {trained} learner"
        raise CheckpointError(f"{path} holds {held}, not the {sensor} learner; put each "
                              "learner's checkpoint in the directory named after it")


def load_policy(path, sensor=None):
    """The trained model of a checkpoint, ready for mc_predict (dropout stays on). With
    ``sensor``, a checkpoint trained for another sensor is a CheckpointError."""
    state = load_checkpoint(path)
    if sensor is not None:
        check_sensor(state, sensor, path)
    model = model_from_checkpoint(state, path)
    model.requires_grad_(False)
    return model


def load_models(models_dir, learners):
    """{learner: model} from ``models_dir/<learner>/checkpoint.pt`` (the layout ``train``
    writes for all learners), or from ``models_dir[learner]/checkpoint.pt`` where
    ``models_dir`` maps learners to directories. Each checkpoint must be its learner's."""
    return {learner: load_policy(directory / "checkpoint.pt", learner)
            for learner, directory in learner_directories(models_dir, learners).items()}


def learner_directories(models_dir, learners):
    """{learner: its directory} of ``models_dir`` (a directory or a dict, see load_models)."""
    if models_dir is None:
        raise ConfigError("no models directory: a learner controller needs one, with "
                          "<learner>/checkpoint.pt for each learner it drives")
    if isinstance(models_dir, dict):
        return {learner: Path(models_dir[learner]) for learner in learners}
    return {learner: Path(models_dir) / learner for learner in learners}
