"""MC-dropout prediction (the paper's eqs. 3-4): the one place that turns a learner's sampled
outputs into a control and its predictive variance.

The input is repeated n_MC times in ONE batch and passed through the network once; every copy
draws its own dropout masks. u = mean of the sampled means (eq. 4); epistemic = their variance
(1/K form, eq. 3); aleatoric = mean of exp(s); variance = epistemic + aleatoric. A deep
ensemble (models.DeepEnsemble) sends copy j to member j % M instead, so that the same moments
are the ensemble's.

In the loop (``mc_predictor``) the same pass can run in ONNX Runtime instead
(learning/onnx_inference.py): the runtime is ``Config.inference``, torch by default
(docs/design.md §9 has the measurements). Training and evaluation stay in torch.

The two camera networks are called one after the other: one vmapped call over stacked
parameters (torch.func) was slower on 2 CPU cores (benchmarks/learning.py prints both).
"""

import os
from dataclasses import dataclass

import numpy as np
import torch

from ebnn_drake.config import DEFAULT_INFERENCE, INFERENCE_RUNTIMES
from ebnn_drake.learning.models import members_of

DEFAULT_N_MC = 10
# Threads for in-the-loop inference (torch's or ONNX Runtime's): 2 where there are 2 cores
# (docs/design.md §9 has the measurements). EBNN_DRAKE_THREADS overrides it (see threads).
INFERENCE_THREADS = min(2, os.cpu_count() or 1)


@dataclass
class Prediction:
    """Per output [steer, throttle]: shape (2,) for one observation, (B, 2) for a batch."""

    mean: np.ndarray
    variance: np.ndarray
    epistemic: np.ndarray
    aleatoric: np.ndarray
    # The observation's first-layer activations (F,), where mc_predictor was asked for them.
    features: np.ndarray | None = None

    def __getitem__(self, index):
        return Prediction(self.mean[index], self.variance[index], self.epistemic[index],
                          self.aleatoric[index])


def threads(n=None):
    """``n`` intra-op threads (default: all cores), unless the environment variable
    EBNN_DRAKE_THREADS says otherwise: set it to 1 while another job keeps a core busy (two
    jobs with 2 torch threads each on 2 cores are much slower)."""
    override = int(os.environ.get("EBNN_DRAKE_THREADS", "0") or 0)
    return override or n or os.cpu_count() or 1


def set_threads(n=None):
    """Torch uses ``threads(n)`` intra-op threads and one inter-op thread."""
    torch.set_num_threads(threads(n))
    try:
        torch.set_num_interop_threads(1)
    except RuntimeError:  # Only settable before the first parallel op; harmless afterwards.
        pass


def torch_device(name):
    """torch.device(name), or a ValueError saying what to do where it is not available."""
    device = torch.device(name)
    if device.type == "cuda" and not torch.cuda.is_available():
        raise ValueError(f"device {name!r}: this torch sees no CUDA device (torch "
                         f"{torch.__version__}, the CPU build unless a CUDA one was installed); "
                         "use --device cpu, or install a CUDA build of torch on a GPU machine")
    return device


def _as_batch(x):
    return torch.as_tensor(np.ascontiguousarray(x)) if isinstance(x, np.ndarray) else x


def moments(means, log_vars):
    """Prediction from sampled outputs of shape (B, n_MC, 2)."""
    means, log_vars = means.double(), log_vars.double()
    epistemic = means.var(1, unbiased=False)
    aleatoric = log_vars.exp().mean(1)
    return Prediction(*(t.cpu().numpy() for t in (means.mean(1), epistemic + aleatoric, epistemic,
                                            aleatoric)))


def check_n_mc(model, n_mc):
    """For a DeepEnsemble of M members ``n_mc`` must be a multiple of M (each member then
    gets n_mc / M copies); raises ValueError if not."""
    members = len(members_of(model))
    if n_mc % members:
        raise ValueError(f"n_mc = {n_mc} is not a multiple of the deep ensemble's {members} "
                         "members; use a multiple so that every member gets the same weight")


def mc_predict_batch(model, x, n_mc=DEFAULT_N_MC, chunk=32):
    """Prediction (arrays (B, 2)) for a batch of observations ``x`` (B, ...): one forward pass
    per ``chunk`` observations, each repeated ``n_mc`` times (see check_n_mc), on the device
    the model is on."""
    check_n_mc(model, n_mc)
    x = _as_batch(x)
    device = next(model.buffers()).device  # Where the model is (a CUDA model runs there).
    parts = []
    with torch.inference_mode():
        for start in range(0, x.shape[0], chunk):
            block = x[start:start + chunk].to(device)
            mean, log_var = model(block.repeat_interleave(n_mc, 0))
            parts.append((mean.view(len(block), n_mc, -1).cpu(),
                          log_var.view(len(block), n_mc, -1).cpu()))
    return moments(torch.cat([m for m, _ in parts]), torch.cat([s for _, s in parts]))


def mc_predict(model, x, n_mc=DEFAULT_N_MC):
    """Prediction (arrays (2,)) for ONE observation ``x`` (e.g. (7,) GPS or (64, 128, 3) image).
    A NaN input (GPS dropout) gives NaN mean and variance: the selector never picks it."""
    return mc_predict_batch(model, _as_batch(x)[None], n_mc)[0]


def mc_predictor(model, n_mc=DEFAULT_N_MC, runtime=DEFAULT_INFERENCE, seed=0, features=False):
    """A function: one observation -> Prediction (arrays (2,)), running ``model`` in
    ``runtime`` ("torch": mc_predict, its masks from torch's RNG; "onnx": onnx_inference.
    OnnxMcPredictor, its noise from a numpy generator seeded with ``seed``). With
    ``features`` the Prediction also holds the observation's first-layer activations (for the
    feature density; in ONNX Runtime they come from the same run)."""
    check_n_mc(model, n_mc)
    if runtime == "torch":
        from ebnn_drake.learning.density import first_layer

        def predict(x):
            p = mc_predict(model, x, n_mc)
            p.features = first_layer(model, _as_batch(x)[None])[0] if features else None
            return p
        return predict
    if runtime == "onnx":
        from ebnn_drake.learning.onnx_inference import OnnxMcPredictor
        predictor = OnnxMcPredictor([model], n_mc, seed=seed, features=features)
        return lambda x: predictor.predict([x])[0]
    raise ValueError(f"inference runtime must be one of {INFERENCE_RUNTIMES}, got {runtime!r}")
