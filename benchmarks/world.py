"""Benchmark of the world and the expert (JSON on stdout): ``python benchmarks/world.py``."""

import json
import sys

from ebnn_drake.bench import run_benchmark
from ebnn_drake.config import load_config

if __name__ == "__main__":
    print(json.dumps(run_benchmark(load_config(), quick="--quick" in sys.argv), indent=2))
