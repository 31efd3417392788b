"""The ONNX Runtime path computes what the torch models compute: the same outputs for the same
dropout noise, and the same MC statistics over many draws."""

import numpy as np
import pytest
import torch

from ebnn_drake.learning.concrete_dropout import noise_shapes
from ebnn_drake.learning.density import first_layer
from ebnn_drake.learning.inference import mc_predict
from ebnn_drake.learning.models import build_model, model_spec
from ebnn_drake.learning.onnx_inference import OnnxMcPredictor

GPS = np.array([1.0, -6.0, 0.1, 0.0, 5.0, 0.0, 0.1], np.float32)
IMAGE = np.random.default_rng(0).integers(0, 256, (64, 128, 3), dtype=np.uint8)
TRACK = {"straight_length_m": 15.0, "radius_m": 6.0}
SPECS = {
    "gps": ("gps", {"track": TRACK}),
    "camera": ("left", {}),
    "gps_fixed_p": ("gps", {"fixed_p": 0.2}),
    "camera_fixed_p": ("right", {"fixed_p": 0.2}),
    "gps_bounded": ("gps", {"log_var_bounds": [-8.0, 2.0]}),
    "gps_ensemble": ("gps", {"ensemble_members": 2}),
    "camera_ensemble": ("left", {"ensemble_members": 2}),
    "gps_readings": ("gps", {"track": TRACK, "readings": 2}),
    "gps_track_input": ("gps", {"track": "input"}),
    "camera_readings": ("left", {"readings": 3}),
}


def model_for(name):
    learner, options = SPECS[name]
    torch.manual_seed(1)
    return build_model(model_spec(learner, "tiny", **options)).requires_grad_(False)


def observation(model_name):
    """One reading, or for temporal context that many different ones stacked."""
    learner, options = SPECS[model_name]
    x = GPS if learner == "gps" else IMAGE
    if options.get("track") == "input":  # The fix and its oval's map.
        return np.r_[GPS, np.float32([15.0, 6.0, 3.0])]
    return np.concatenate([np.roll(x, j, 0) for j in range(options.get("readings", 1))], -1)


@pytest.mark.parametrize("name", SPECS)
def test_same_noise_same_outputs(name):
    model, x, n_mc = model_for(name), observation(name), 4
    predictor = OnnxMcPredictor([model], n_mc)
    noise = predictor.draw_noise()
    assert [u.shape for u in noise] == noise_shapes(model, n_mc)
    (mean, log_var), = predictor.outputs([x], noise)
    with torch.no_grad():
        expected = model(torch.from_numpy(x)[None].expand(n_mc, *x.shape),
                         [torch.from_numpy(u) for u in noise])
    np.testing.assert_allclose(mean, expected[0].numpy(), rtol=1e-4, atol=1e-5)
    np.testing.assert_allclose(log_var, expected[1].numpy(), rtol=1e-4, atol=1e-4)
    if noise:  # Other noise, other masks.
        (other, _), = predictor.outputs([x])
        assert not np.allclose(other, mean)


@pytest.mark.parametrize("name", ["gps", "camera", "camera_ensemble", "camera_readings"])
def test_features_from_the_mc_run_are_the_densitys_first_layer(name):
    """The feature density's activations come out of the same ONNX run as the MC samples."""
    model, x = model_for(name), observation(name)
    (prediction,) = OnnxMcPredictor([model], n_mc=4, features=True).predict([x])
    np.testing.assert_allclose(prediction.features, first_layer(model, x[None])[0], rtol=1e-4,
                               atol=1e-5)
    (plain,) = OnnxMcPredictor([model], n_mc=4).predict([x])
    assert plain.features is None


def test_one_graph_for_several_learners_is_each_learner_alone():
    models = [model_for("gps"), model_for("camera")]
    together = OnnxMcPredictor(models, n_mc=3)
    noise = together.draw_noise()
    split = len(noise_shapes(models[0], 3))
    outputs = together.outputs([GPS, IMAGE], noise)
    for model, x, own, out in zip(models, (GPS, IMAGE), (noise[:split], noise[split:]), outputs):
        (alone,) = OnnxMcPredictor([model], n_mc=3).outputs([x], own)
        np.testing.assert_allclose(out[0], alone[0], rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("name", ["gps", "camera", "gps_fixed_p"])
def test_mc_statistics_match_between_runtimes(name):
    """Over 2000 draws in one pass the MC mean and variances of the two runtimes agree (the
    torch masks and the ONNX noise come from different generators)."""
    model, x, n_mc = model_for(name), observation(name), 2000
    torch.manual_seed(0)
    eager = mc_predict(model, x, n_mc)
    onnx = OnnxMcPredictor([model], n_mc, seed=0).predict([x])[0]
    assert np.all(eager.epistemic > 0)
    spread = np.sqrt(eager.epistemic / n_mc)  # Standard error of the MC mean.
    np.testing.assert_array_less(np.abs(onnx.mean - eager.mean), 5 * spread + 1e-6)
    np.testing.assert_allclose(onnx.epistemic, eager.epistemic, rtol=0.2)
    np.testing.assert_allclose(onnx.aleatoric, eager.aleatoric, rtol=0.2)


def test_a_deep_ensemble_needs_n_mc_a_multiple_of_its_members():
    with pytest.raises(ValueError, match="not a multiple"):
        OnnxMcPredictor([model_for("gps_ensemble")], n_mc=3)
