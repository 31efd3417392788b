"""MC-dropout prediction with ONNX Runtime: the in-the-loop alternative to inference.mc_predict.

At load time the torch models are exported (TorchScript exporter, in memory, offline) to one
graph that takes the observation once, runs the n_MC copies inside (models.mc_forward), and
takes every dropout layer's mask as an input; the uniform noise is drawn here with numpy and
turned into the masks in one vectorised pass (Masks), the same function as the layers' own.
So for the same noise the graph computes what the torch model computes, to float32 rounding;
the moments (eqs. 3-4) are inference.moments, the same as the torch path's. With
``features`` the same run also returns each observation's first-layer activations, for the
learner's feature density (learning/density.py).

ORT runs with ``session.intra_op.allow_spinning = 0``: a spinning worker pool, idle between
ticks, would take the core that the simulation and the renderer need (docs/design.md §9).
"""

import copy
import io
import warnings

import numpy as np
import torch
from scipy.special import expit
from torch import nn

from ebnn_drake.learning.concrete_dropout import EPS, drawing_layers, noise_shapes
from ebnn_drake.learning.density import first_layer_activations
from ebnn_drake.learning.inference import (
    DEFAULT_N_MC,
    INFERENCE_THREADS,
    check_n_mc,
    moments,
    threads,
)
from ebnn_drake.learning.models import GpsNet, mc_forward


def _hypot(g, x, y):
    return g.op("Sqrt", g.op("Add", g.op("Mul", x, x), g.op("Mul", y, y)))


# GpsNet's track features use torch.hypot, which the exporter has no ONNX form for.
torch.onnx.register_custom_op_symbolic("aten::hypot", _hypot, 9)


class _McPass(nn.Module):
    """The exported function: (observation (1, ...) per model, then each model's noise) ->
    (mean (n_mc, 2), s (n_mc, 2)) per model, and with ``features`` also the observation's
    first-layer activations (1, F) (density.first_layer_activations) after them."""

    def __init__(self, models, n_mc, features=False):
        super().__init__()
        self.nets, self.n_mc, self.features = nn.ModuleList(models), n_mc, features
        self.noise_counts = [len(noise_shapes(m, n_mc)) for m in models]

    def forward(self, *inputs):
        noise = iter(inputs[len(self.nets):])
        outputs = []
        for net, x, count in zip(self.nets, inputs, self.noise_counts):
            outputs += mc_forward(net, x, self.n_mc, [next(noise) for _ in range(count)])
            if self.features:
                outputs.append(first_layer_activations(net, x))
        return tuple(outputs)


def observation_example(model):
    """A (1, ...) observation of the model's input type: GPS float32 or an image uint8."""
    dtype = torch.float32 if isinstance(model, GpsNet) else torch.uint8
    return torch.zeros((1, *model.input_shape), dtype=dtype)


def export_onnx(models, n_mc=DEFAULT_N_MC, features=False):
    """The ONNX bytes of one graph evaluating ``models`` (a list) at ``n_mc`` copies each (and
    with ``features`` each observation's first-layer activations). The graph takes each
    drawing layer's scaled mask (ConcreteDropout.multiplier of its noise, see Masks), not the
    noise itself: a hundred small elementwise ops per camera net fewer."""
    for model in models:
        check_n_mc(model, n_mc)
    models = copy.deepcopy(list(models))
    for layer in (m for model in models for m in drawing_layers(model)):
        layer.takes_multiplier = True
    wrapper = _McPass(models, n_mc, features).eval()
    noise = [torch.rand(shape) for m in models for shape in noise_shapes(m, n_mc)]
    inputs = (*(observation_example(m) for m in models), *noise)
    names = [f"observation_{i}" for i in range(len(models))] + [
        f"mask_{i}" for i in range(len(noise))]
    buffer = io.BytesIO()
    with warnings.catch_warnings(), torch.no_grad():
        warnings.simplefilter("ignore")  # The TorchScript exporter's deprecation notice.
        kinds = ("mean", "log_var", "features") if features else ("mean", "log_var")
        torch.onnx.export(wrapper, inputs, buffer, dynamo=False, input_names=names,
                          output_names=[f"{k}_{i}" for i in range(len(models)) for k in kinds])
    return buffer.getvalue()


class Masks:
    """ConcreteDropout.multiplier of every drawing layer of ``models`` at once, in numpy on
    the layers' noise concatenated (float32, the same formula and order as torch's)."""

    def __init__(self, models, n_mc):
        layers = [m for model in models for m in drawing_layers(model)]
        self.shapes = [m.noise_shape(n_mc) for m in layers]
        self.sizes = [int(np.prod(s)) for s in self.shapes]
        with torch.no_grad():
            per_layer = np.array([
                (m.p.item(), (torch.log(m.p + EPS) - torch.log(1.0 - m.p + EPS)).item(),
                 m.temperature, m.learned) for m in layers], np.float64).reshape(-1, 4)
        p, self.logit_p, self.temperature, learned = np.repeat(
            per_layer, self.sizes, axis=0).T.astype(np.float32)
        self.p, self.keep, self.learned = p, np.float32(1.0) - p, learned.astype(bool)

    def split(self, flat):
        """A flat array of all layers' values -> one array of noise_shape per layer."""
        return [part.reshape(shape) for part, shape in
                zip(np.split(flat, np.cumsum(self.sizes)[:-1]), self.shapes)]

    def __call__(self, noise):
        """The scaled masks (per layer, of its noise_shape) for the flat noise (float32)."""
        one, eps = np.float32(1.0), np.float32(EPS)
        relaxed = ((self.logit_p + np.log(noise + eps)) - np.log(one - noise + eps)) / self.temperature
        drop = np.where(self.learned, expit(relaxed), noise < self.p)
        return self.split(((one - drop) / self.keep).astype(np.float32))


def session(onnx_bytes, n_threads=INFERENCE_THREADS, profile=None, optimization="all"):
    """An ORT CPU session: ``threads(n_threads)`` intra-op threads (the caller's included),
    one inter-op thread, sequential execution, no spinning, ORT's graph ``optimization``
    level ("all", its default, or "extended": without the blocked NCHWc layout); with
    ``profile`` (a path prefix) ORT's profiler on (benchmarks/camera_ops.py)."""
    import onnxruntime as ort

    options = ort.SessionOptions()
    options.graph_optimization_level = getattr(
        ort.GraphOptimizationLevel, f"ORT_ENABLE_{optimization.upper()}")
    if profile is not None:
        options.enable_profiling, options.profile_file_prefix = True, str(profile)
    options.intra_op_num_threads, options.inter_op_num_threads = threads(n_threads), 1
    options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    options.add_session_config_entry("session.intra_op.allow_spinning", "0")
    options.add_session_config_entry("session.inter_op.allow_spinning", "0")
    return ort.InferenceSession(onnx_bytes, options, providers=["CPUExecutionProvider"])


class OnnxMcPredictor:
    """MC prediction for one or more learners in one ORT session. Each BnnPolicy has its own
    for its one learner: one graph for all three learners was no faster (docs/design.md §9;
    benchmarks/inference_runtimes.py measures both).

    ``predict([x_0, x_1, ...])`` -> [Prediction (arrays (2,))] for one observation per model,
    the noise drawn from ``seed``; ``predict(xs, noise)`` uses given noise (a list of arrays,
    see ``noise_shapes``), for comparisons with the torch models. With ``features`` each
    Prediction also holds the observation's first-layer activations (F,) from the same run,
    for the learner's feature density.
    """

    def __init__(self, models, n_mc=DEFAULT_N_MC, n_threads=INFERENCE_THREADS, seed=0,
                 features=False):
        self.n_mc, self.features = int(n_mc), features
        self.masks = Masks(models, self.n_mc)
        self.session = session(export_onnx(list(models), self.n_mc, features), n_threads)
        self.names = [i.name for i in self.session.get_inputs()]
        self.dtypes = [np.float32 if isinstance(m, GpsNet) else np.uint8 for m in models]
        self.rng = np.random.default_rng(seed)

    def draw_noise(self):
        """Fresh uniform noise for every drawing layer (one numpy draw, split)."""
        return self.masks.split(self.rng.random(sum(self.masks.sizes), dtype=np.float32))

    def outputs(self, observations, noise=None):
        """The sampled (mean, s) arrays (n_mc, 2) of each model (and with ``features`` its
        activations (1, F) as a third)."""
        feeds = [np.asarray(x, dtype)[None] for x, dtype in zip(observations, self.dtypes)]
        if noise is None:
            flat = self.rng.random(sum(self.masks.sizes), dtype=np.float32)
        else:
            flat = np.concatenate([np.asarray(u, np.float32).ravel() for u in noise] or [[]])
        feeds += self.masks(flat)
        out = self.session.run(None, dict(zip(self.names, feeds)))
        step = 3 if self.features else 2
        return [tuple(out[i:i + step]) for i in range(0, len(out), step)]

    def predict(self, observations, noise=None):
        predictions = []
        for m, s, *features in self.outputs(observations, noise):
            p = moments(torch.from_numpy(m)[None], torch.from_numpy(s)[None])[0]
            p.features = features[0][0].astype(np.float64) if features else None
            predictions.append(p)
        return predictions
