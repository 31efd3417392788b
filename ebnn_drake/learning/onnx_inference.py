"""MC-dropout prediction with ONNX Runtime: the in-the-loop alternative to inference.mc_predict.

At load time the torch models are exported (TorchScript exporter, in memory, offline) to one
graph that takes the observation once, repeats it n_MC times inside, and takes every dropout
layer's uniform noise as an input (models' ``forward(x, noise)``); the noise is drawn here with
numpy. For the same noise the graph computes what the torch model computes, to float32
rounding; the moments (eqs. 3-4) are inference.moments, the same as the torch path's.

ORT runs with ``session.intra_op.allow_spinning = 0``: a spinning worker pool, idle between
ticks, would take the core that the simulation and the renderer need (docs/design.md §9).
"""

import io
import warnings

import numpy as np
import torch
from torch import nn

from ebnn_drake.learning.concrete_dropout import noise_shapes
from ebnn_drake.learning.inference import (
    DEFAULT_N_MC,
    INFERENCE_THREADS,
    check_n_mc,
    moments,
    threads,
)
from ebnn_drake.learning.models import IMAGE_SHAPE, GpsNet


def _hypot(g, x, y):
    return g.op("Sqrt", g.op("Add", g.op("Mul", x, x), g.op("Mul", y, y)))


# GpsNet's track features use torch.hypot, which the exporter has no ONNX form for.
torch.onnx.register_custom_op_symbolic("aten::hypot", _hypot, 9)


class _McPass(nn.Module):
    """The exported function: (observation (1, ...) per model, then each model's noise) ->
    (mean (n_mc, 2), s (n_mc, 2)) per model."""

    def __init__(self, models, n_mc):
        super().__init__()
        self.nets, self.n_mc = nn.ModuleList(models), n_mc
        self.noise_counts = [len(noise_shapes(m, n_mc)) for m in models]

    def forward(self, *inputs):
        noise = iter(inputs[len(self.nets):])
        outputs = []
        for net, x, count in zip(self.nets, inputs, self.noise_counts):
            outputs += net(x.expand(self.n_mc, *x.shape[1:]), [next(noise) for _ in range(count)])
        return tuple(outputs)


def observation_example(model):
    """A (1, ...) observation of the model's input type: GPS float32 or an image uint8."""
    if isinstance(model, GpsNet):
        return torch.zeros((1, 7))
    return torch.zeros((1, *getattr(model, "image_shape", IMAGE_SHAPE)), dtype=torch.uint8)


def export_onnx(models, n_mc=DEFAULT_N_MC):
    """The ONNX bytes of one graph evaluating ``models`` (a list) at ``n_mc`` copies each."""
    for model in models:
        check_n_mc(model, n_mc)
    wrapper = _McPass(models, n_mc).eval()
    noise = [torch.rand(shape) for m in models for shape in noise_shapes(m, n_mc)]
    inputs = (*(observation_example(m) for m in models), *noise)
    names = [f"observation_{i}" for i in range(len(models))] + [
        f"noise_{i}" for i in range(len(noise))]
    buffer = io.BytesIO()
    with warnings.catch_warnings(), torch.no_grad():
        warnings.simplefilter("ignore")  # The TorchScript exporter's deprecation notice.
        torch.onnx.export(wrapper, inputs, buffer, dynamo=False, input_names=names,
                          output_names=[f"{k}_{i}" for i in range(len(models))
                                        for k in ("mean", "log_var")])
    return buffer.getvalue()


def session(onnx_bytes, n_threads=INFERENCE_THREADS):
    """An ORT CPU session: ``threads(n_threads)`` intra-op threads (the caller's included),
    one inter-op thread, sequential execution, no spinning."""
    import onnxruntime as ort

    options = ort.SessionOptions()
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
    see ``noise_shapes``), for comparisons with the torch models.
    """

    def __init__(self, models, n_mc=DEFAULT_N_MC, n_threads=INFERENCE_THREADS, seed=0):
        self.n_mc = int(n_mc)
        self.shapes = [shape for m in models for shape in noise_shapes(m, self.n_mc)]
        self.session = session(export_onnx(list(models), self.n_mc), n_threads)
        self.names = [i.name for i in self.session.get_inputs()]
        self.dtypes = [np.float32 if isinstance(m, GpsNet) else np.uint8 for m in models]
        self.rng = np.random.default_rng(seed)
        self.sizes = [int(np.prod(s)) for s in self.shapes]

    def draw_noise(self):
        """Fresh uniform noise for every drawing layer (one numpy draw, split)."""
        flat = self.rng.random(sum(self.sizes), dtype=np.float32)
        return [part.reshape(shape) for part, shape in
                zip(np.split(flat, np.cumsum(self.sizes)[:-1]), self.shapes)]

    def outputs(self, observations, noise=None):
        """The sampled (mean, s) arrays (n_mc, 2) of each model."""
        feeds = [np.asarray(x, dtype)[None] for x, dtype in zip(observations, self.dtypes)]
        feeds += self.draw_noise() if noise is None else [np.asarray(u, np.float32)
                                                            for u in noise]
        out = self.session.run(None, dict(zip(self.names, feeds)))
        return list(zip(out[::2], out[1::2]))

    def predict(self, observations, noise=None):
        return [moments(torch.from_numpy(m)[None], torch.from_numpy(s)[None])[0]
                for m, s in self.outputs(observations, noise)]
