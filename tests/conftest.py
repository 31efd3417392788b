"""What several test files share: a small oval and untrained tiny learners on disk."""

import numpy as np
import pytest
import torch

from ebnn_drake.config import LEARNERS, Config, TrackConfig
from ebnn_drake.files import write_json
from ebnn_drake.learning.calibration import CALIBRATION, calibration
from ebnn_drake.learning.checkpoint import save_checkpoint
from ebnn_drake.learning.density import FeatureDensity
from ebnn_drake.learning.inference import mc_predict_batch
from ebnn_drake.learning.models import build_model, model_spec

# A 43 m lap (two 6 m straights, 5 m turns, 3 m wide): closed-loop tests stay short.
SMALL_TRACK = TrackConfig(6.0, 5.0, 3.0)


@pytest.fixture(scope="session")
def small():
    """The run Config on the small oval."""
    return Config(track=SMALL_TRACK)


@pytest.fixture
def world_builder(small):
    """A DiagramBuilder with the world (builder.add_world) on the small oval in it."""
    from pydrake.systems.framework import DiagramBuilder

    from ebnn_drake.builder import add_world
    builder = DiagramBuilder()
    return builder, add_world(builder, small)


def save_tiny_learner(path, learner, seed=0):
    """An untrained tiny-profile learner's checkpoint at ``path``, recorded for ``learner``,
    with a fail-safe calibration from its variance and a feature density, both from random
    inputs (it has no data)."""
    torch.manual_seed(seed)
    spec = model_spec(learner, "tiny")
    model = build_model(spec)
    save_checkpoint(path, model, spec, learner, epoch=0)
    rng = np.random.default_rng(seed)
    inputs = (rng.normal(size=(64, 7)).astype(np.float32) if learner == "gps"
              else rng.integers(0, 256, (64, *spec["image_shape"]), dtype=np.uint8))
    write_json(path.parent / CALIBRATION, calibration(
        mc_predict_batch(model, inputs).variance, "random inputs (an untrained test learner)"))
    FeatureDensity.fit(model, inputs[:48], inputs[48:], seed).save(path.parent)


@pytest.fixture(scope="session")
def tiny_models(tmp_path_factory):
    """A models directory of untrained tiny learners (``<learner>/checkpoint.pt``): they do
    not drive well, but run every path a trained one does."""
    out = tmp_path_factory.mktemp("tiny_models")
    for learner in LEARNERS:
        save_tiny_learner(out / learner / "checkpoint.pt", learner)
    return out
