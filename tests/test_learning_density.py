"""FeatureDensity: the learner's first-layer activations scored against its clean frames."""

import numpy as np
import pytest
import torch

from ebnn_drake.learning.checkpoint import CheckpointError
from ebnn_drake.learning.density import (
    DENSITY,
    PRIOR_VARIANCE,
    FeatureDensity,
    first_layer,
)
from ebnn_drake.learning.models import build_model, model_spec


def tiny(learner):
    torch.manual_seed(0)
    return build_model(model_spec(learner, "tiny")).requires_grad_(False)


def gps_frames(rng, n):
    """GPS rows around a lap of the default oval at ~5 m/s (noise on every component)."""
    t = rng.uniform(0, 2 * np.pi, n)
    rows = np.c_[8 * np.cos(t), 5 * np.sin(t), t + np.pi / 2, np.zeros(n), np.full(n, 5.0),
                 np.zeros(n), np.full(n, 0.8)]
    return (rows + 0.05 * rng.standard_normal(rows.shape)).astype(np.float32)


def test_first_layer_is_deterministic_and_pooled_per_channel_for_a_camera():
    model = tiny("left")
    images = np.random.default_rng(0).integers(0, 256, (5, 64, 128, 3), dtype=np.uint8)
    a, b = first_layer(model, images), first_layer(model, images)
    np.testing.assert_array_equal(a, b)  # No dropout masks drawn.
    channels = model.features[0].layer.out_channels
    assert a.shape == (5, 2 * channels)  # Mean and max of each channel.
    assert first_layer(tiny("gps"), gps_frames(np.random.default_rng(0), 3)).shape == (3, 32)


def test_clean_frames_sit_below_the_threshold_and_far_ones_above():
    model, rng = tiny("gps"), np.random.default_rng(0)
    density = FeatureDensity.fit(model, gps_frames(rng, 2000), gps_frames(rng, 500))
    clean = density.score(model, gps_frames(rng, 500))
    assert np.mean(clean <= 1.0) >= 0.99  # The threshold: the held-out 99.9th percentile.
    assert np.median(clean) < 0.8  # A Gaussian's median distance is well inside its tail.
    jumped = gps_frames(rng, 50)
    jumped[:, :2] += 6.0  # 6 m off the line: far outside the clean frames' activations.
    assert np.all(density.score(model, jumped) > 1.0)
    nan = gps_frames(rng, 2)
    nan[1] = np.nan
    score = density.score(model, nan)
    assert np.isfinite(score[0]) and score[1] == np.inf


def test_a_black_frame_is_out_of_distribution_for_a_camera_fitted_on_textured_frames():
    model, rng = tiny("right"), np.random.default_rng(1)
    frames = lambda n: rng.integers(60, 200, (n, 64, 128, 3), dtype=np.uint8)
    density = FeatureDensity.fit(model, frames(300), frames(100))
    assert density.score(model, np.zeros((1, 64, 128, 3), np.uint8))[0] > 10.0


def test_save_load_round_trip_and_a_corrupt_file_says_what_to_do(tmp_path):
    model, rng = tiny("gps"), np.random.default_rng(0)
    density = FeatureDensity.fit(model, gps_frames(rng, 200), gps_frames(rng, 100))
    assert FeatureDensity.load(tmp_path) is None
    density.save(tmp_path)
    loaded = FeatureDensity.load(tmp_path)
    x = gps_frames(rng, 20)
    np.testing.assert_allclose(loaded.score(model, x), density.score(model, x), rtol=1e-4)
    (tmp_path / DENSITY).write_bytes(b"not an npz")
    with pytest.raises(CheckpointError, match="unreadable.*ebnn-drake calibrate"):
        FeatureDensity.load(tmp_path)


def test_the_out_of_distribution_variance_is_none_in_distribution_and_the_prior_far_out():
    model, rng = tiny("gps"), np.random.default_rng(0)
    density = FeatureDensity.fit(model, gps_frames(rng, 2000), gps_frames(rng, 500))
    clean = density.score(model, gps_frames(rng, 500))
    assert np.median(density.ood_variance(clean)) < 1e-2 * PRIOR_VARIANCE
    np.testing.assert_allclose(density.ood_probability([1.0, np.inf]), [0.5, 1.0])
    far = density.ood_variance(np.array([2.0, 50.0, 1e9, np.inf]))
    np.testing.assert_allclose(far, PRIOR_VARIANCE, rtol=1e-6)
    assert np.all(np.diff(density.ood_probability(np.linspace(0, 3, 50))) >= 0)
