"""Benchmark of the ensemble in the loop (JSON on stdout):
``python benchmarks/ensemble.py [--quick] [MODELS_DIR]`` (default: the shipped learners).

Ensemble tick latency p50/p99 (three learners, n_MC = 10) in each inference runtime (torch,
ONNX Runtime) in the same run, the achieved GFLOP/s as a fraction of this machine's matmul
GFLOP/s, and the closed-loop realtime factor. Same as
``ebnn-drake bench --ensemble``."""

import json
import sys

from ebnn_drake.bench import run_ensemble_benchmark
from ebnn_drake.config import load_config
from ebnn_drake.weights import shipped_models

if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--quick"]
    models = args[0] if args else shipped_models()
    print(json.dumps(run_ensemble_benchmark(load_config(), models, "--quick" in sys.argv),
                     indent=2))
