import numpy as np
import torch

from ebnn_drake.learning.concrete_dropout import concrete_layers
from ebnn_drake.learning.inference import mc_predict, mc_predict_batch
from ebnn_drake.learning.models import build_model, model_spec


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
