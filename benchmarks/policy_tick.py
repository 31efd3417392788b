"""Latency of the three shipped learners' ``BnnPolicy.predict`` (n_MC = 10, each with its
feature density, as in the loop), JSON on stdout:
``python benchmarks/policy_tick.py [onnx|torch]``.

The same few lines work at any commit since the feature density, so two commits compare
by running this at each, alternately, a few times: ``bench --ensemble`` can only time the
runtimes of the one checkout it runs in.
"""

import json
import sys
import time

import numpy as np

from ebnn_drake.builder import gps_observation, load_densities
from ebnn_drake.config import LEARNERS, TrackConfig
from ebnn_drake.learning.checkpoint import load_models
from ebnn_drake.learning.inference import INFERENCE_THREADS, set_threads
from ebnn_drake.systems.bnn_policy import BnnPolicy
from ebnn_drake.weights import shipped_models

if __name__ == "__main__":
    runtime = sys.argv[1] if len(sys.argv) > 1 else "onnx"
    set_threads(INFERENCE_THREADS)
    models, densities = load_models(shipped_models(), LEARNERS), load_densities(
        shipped_models(), LEARNERS)
    policies = {n: BnnPolicy(models[n], 10, runtime, density=densities[n]) for n in LEARNERS}
    rng = np.random.default_rng(0)
    fix = [1.0, -6.0, 0.1, 0.0, 5.0, 0.0, 0.1]
    observations = {"gps": gps_observation(models["gps"], fix, TrackConfig()),
                    **{side: rng.integers(0, 256, (64, 128, 3), dtype=np.uint8)
                       for side in ("left", "right")}}
    times = {n: [] for n in ("tick", *LEARNERS)}
    for i in range(320):
        start = time.perf_counter()
        for n in LEARNERS:
            t = time.perf_counter()
            policies[n].predict(observations[n])
            times[n].append(1e3 * (time.perf_counter() - t))
        times["tick"].append(1e3 * (time.perf_counter() - start))
    print(json.dumps({"runtime": runtime, **{f"{n}_ms_p50": float(np.median(v[20:]))
                                             for n, v in times.items()}}))
