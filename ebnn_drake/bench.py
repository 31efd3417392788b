"""Timing benchmarks of the world and the expert; ``ebnn-drake bench`` prints them as JSON.

Timings are wall-clock on whatever machine runs them (named in the output): compare ratios,
not absolute numbers, across machines.
"""

import os
import platform
import tempfile

import numpy as np

from ebnn_drake.camera_scene import measure_render_ms
from ebnn_drake.run import drive


def _percentiles(name, values):
    values = np.asarray(values, dtype=float)
    return {f"{name}_p50": float(np.percentile(values, 50)),
            f"{name}_p99": float(np.percentile(values, 99)), f"{name}_n": int(values.size)}


def run_benchmark(config, quick=False):
    """DDP solve times and realtime factor from an expert drive with both cameras rendering
    every tick, plus per-frame render times."""
    laps = 1 if quick else 3
    with tempfile.TemporaryDirectory() as out:
        summary, solve_ms = drive(config, "expert", laps, out_dir=out, progress=False,
                                  replay=False, return_solve_times=True)
    render_ms = measure_render_ms(50 if quick else 300, config)
    return {
        "machine": f"{platform.node()} ({platform.processor() or platform.machine()}, "
                   f"{os.cpu_count()} cpus)",
        **_percentiles("ddp_solve_ms", solve_ms),
        **_percentiles("render_ms", render_ms),
        "expert_realtime_factor": summary["realtime_factor"],
        "expert_laps": laps,
        "expert_mean_speed_mps": summary["mean_speed_mps"],
        "expert_rms_lateral_error_m": summary["rms_lateral_error_m"],
    }
