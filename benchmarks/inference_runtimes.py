"""How the in-the-loop MC inference was chosen (JSON on stdout):
``python benchmarks/inference_runtimes.py [--quick] [MODELS_DIR]`` (default: the shipped
learners).

One tick of all three learners (n_MC = 10, one observation each) in: torch eager with 1 and 2
threads; ONNX Runtime with one session per learner (what BnnPolicy does) or one graph holding
all three, with 1 or 2 intra-op threads; and one graph run with 2 inter-op threads in ORT's
parallel mode. Every variant runs in alternating rounds of 10 ticks in this one process, so
their ratios hold under a load that shifts while it runs.
"""

import json
import os
import sys

import numpy as np
import torch

from ebnn_drake.bench import machine, timings_ms
from ebnn_drake.config import LEARNERS
from ebnn_drake.learning.checkpoint import load_models
from ebnn_drake.learning.inference import mc_predict
from ebnn_drake.learning.onnx_inference import OnnxMcPredictor, export_onnx
from ebnn_drake.weights import shipped_models


def parallel_graph(models):
    """One graph for all three, its branches on 2 inter-op threads (ORT_PARALLEL)."""
    import onnxruntime as ort

    predictor = OnnxMcPredictor(models, n_threads=1)
    options = ort.SessionOptions()
    options.intra_op_num_threads, options.inter_op_num_threads = 1, 2
    options.execution_mode = ort.ExecutionMode.ORT_PARALLEL
    for pool in ("intra_op", "inter_op"):
        options.add_session_config_entry(f"session.{pool}.allow_spinning", "0")
    predictor.session = ort.InferenceSession(export_onnx(models), options,
                                             providers=["CPUExecutionProvider"])
    return predictor


def torch_tick(models, observations, n_threads):
    torch.set_num_threads(n_threads)
    for model, x in zip(models, observations):
        mc_predict(model, x)


def main(models_dir, quick=False):
    torch.set_num_interop_threads(1)
    models = list(load_models(models_dir, LEARNERS).values())
    rng = np.random.default_rng(0)
    observations = [np.array([1.0, -6.0, 0.1, 0.0, 5.0, 0.0, 0.1], np.float32),
                    *rng.integers(0, 256, (2, 64, 128, 3), dtype=np.uint8)]
    one = {n: OnnxMcPredictor(models, n_threads=n) for n in (1, 2)}
    each = {n: [OnnxMcPredictor([m], n_threads=n) for m in models] for n in (1, 2)}
    parallel = parallel_graph(models)
    variants = {
        **{f"torch_eager_{n}_threads": lambda n=n: torch_tick(models, observations, n)
           for n in (1, 2)},
        **{f"onnx_per_learner_{n}_threads": lambda n=n: [
            p.predict([x]) for p, x in zip(each[n], observations)] for n in (1, 2)},
        **{f"onnx_one_graph_{n}_threads": lambda n=n: one[n].predict(observations)
           for n in (1, 2)},
        "onnx_one_graph_2_inter_op_parallel": lambda: parallel.predict(observations),
    }
    times = {name: [] for name in variants}
    for _ in range(3 if quick else 20):
        for name, tick in variants.items():
            times[name] += timings_ms(tick, 10, warmup=1)
    return {"machine": machine(), "load_average_1min_at_end": os.getloadavg()[0],
            **{name: {"tick_ms_p50": float(np.percentile(t, 50)),
                      "tick_ms_p99": float(np.percentile(t, 99))} for name, t in times.items()}}


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--quick"]
    print(json.dumps(main(args[0] if args else shipped_models(), "--quick" in sys.argv),
                     indent=2))
