import numpy as np
import pytest
import torch

from ebnn_drake.learning.concrete_dropout import concrete_layers
from ebnn_drake.learning.inference import mc_predict, mc_predict_batch
from ebnn_drake.learning.models import build_model, conv_linear_flops, members_of, model_spec
from ebnn_drake.systems.bnn_policy import BnnPolicy


def set_p(model, logit):
    with torch.no_grad():
        for layer in concrete_layers(model):
            layer.p_logit.fill_(logit)


def gps_model(seed=0):
    torch.manual_seed(seed)
    return build_model(model_spec("gps", "tiny"))


def test_p_to_zero_gives_zero_epistemic_variance():
    model = gps_model()
    set_p(model, -30.0)
    prediction = mc_predict(model, np.ones(7, np.float32), n_mc=10)
    assert prediction.mean.shape == (2,)
    assert np.all(prediction.epistemic < 1e-12)
    assert np.allclose(prediction.variance, prediction.aleatoric)


def test_nonzero_p_gives_epistemic_variance():
    prediction = mc_predict(gps_model(), np.ones(7, np.float32), n_mc=10)
    assert np.all(prediction.epistemic > 0)


def test_mc_batch_is_one_forward_call_and_matches_numpy_decomposition():
    model = gps_model()
    calls = []
    model.register_forward_hook(lambda m, args, out: calls.append((args[0].shape, out)))
    x = np.random.default_rng(0).normal(size=7).astype(np.float32)
    prediction = mc_predict(model, x, n_mc=10)
    assert len(calls) == 1 and calls[0][0] == (10, 7)
    means, log_vars = (t.double().numpy() for t in calls[0][1])
    assert np.allclose(prediction.mean, means.mean(0))
    epistemic = (means ** 2).mean(0) - means.mean(0) ** 2  # The paper's eq. (3).
    assert np.allclose(prediction.epistemic, epistemic, atol=1e-12)
    assert np.allclose(prediction.aleatoric, np.exp(log_vars).mean(0))
    assert np.allclose(prediction.variance, epistemic + np.exp(log_vars).mean(0))


def test_batched_prediction_shapes_and_chunks():
    model = gps_model()
    x = np.random.default_rng(1).normal(size=(25, 7)).astype(np.float32)
    prediction = mc_predict_batch(model, x, n_mc=4, chunk=10)
    assert prediction.mean.shape == prediction.variance.shape == (25, 2)
    assert prediction[3].mean.shape == (2,)


def test_thread_override_from_the_environment(monkeypatch):
    from ebnn_drake.learning.inference import set_threads
    before = torch.get_num_threads()
    monkeypatch.setenv("EBNN_DRAKE_THREADS", "1")
    set_threads(2)
    assert torch.get_num_threads() == 1
    monkeypatch.delenv("EBNN_DRAKE_THREADS")
    set_threads(before)
    assert torch.get_num_threads() == before


def ensemble(members=3, learner="gps"):
    torch.manual_seed(0)
    return build_model(model_spec(learner, "tiny", ensemble_members=members))


def test_deep_ensemble_mc_moments_are_the_moments_over_its_members():
    model = ensemble(3)
    x = np.random.default_rng(2).normal(size=(5, 7)).astype(np.float32)
    with torch.no_grad():
        outputs = [m(torch.from_numpy(x)) for m in members_of(model)]
    means = np.stack([mean.double().numpy() for mean, _ in outputs])  # (M, B, 2)
    variances = np.stack([np.exp(s.double().numpy()) for _, s in outputs])
    assert np.all(means.var(0) > 0)  # The members disagree.
    for n_mc, chunk in ((3, 32), (6, 2)):
        prediction = mc_predict_batch(model, x, n_mc=n_mc, chunk=chunk)
        assert np.allclose(prediction.mean, means.mean(0), atol=1e-7)
        assert np.allclose(prediction.epistemic, means.var(0), rtol=1e-5, atol=1e-12)
        assert np.allclose(prediction.aleatoric, variances.mean(0), rtol=1e-6)
        assert np.allclose(prediction.variance, means.var(0) + variances.mean(0), rtol=1e-5)
    single = mc_predict(model, x[1], n_mc=9)
    assert np.allclose(single.epistemic, means[:, 1].var(0), rtol=1e-5, atol=1e-12)


def test_deep_ensemble_needs_n_mc_a_multiple_of_its_members():
    with pytest.raises(ValueError, match="n_mc = 10 is not a multiple .* 3 members"):
        mc_predict(ensemble(3), np.ones(7, np.float32), n_mc=10)


def test_a_camera_ensemble_predicts_and_a_gps_ensemble_drives_a_bnn_policy():
    camera = ensemble(2, "left")
    prediction = mc_predict(camera, np.full((64, 128, 3), 90, np.uint8), n_mc=4)
    assert np.all(prediction.epistemic > 0)
    one = conv_linear_flops(build_model(model_spec("left", "tiny")), (64, 128, 3))
    assert conv_linear_flops(camera, (64, 128, 3)) == one  # One member per sample.
    out = BnnPolicy(ensemble(2), n_mc=4).predict(np.array([1.0, -6.0, 0.1, 0.0, 5.0, 0.0, 0.1]))
    assert out["control"].shape == (2,) and np.all(out["epistemic"] > 0)
