"""Closed-loop expert runs (VehiclePlant + MpcDdpExpert): solve times and driving quality.

``python benchmarks/ddp.py`` drives 10 laps on several ovals and prints, per oval, the mean
speed, RMS and max |lateral error|, solve-time percentiles and the realtime factor.
"""

import dataclasses
import json
import sys
import time

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import LogVectorOutput

from ebnn_drake.config import TICK_S, Config, TrackConfig
from ebnn_drake.ddp import DdpSolver
from ebnn_drake.systems.mpc_ddp_expert import add_mpc_ddp_expert
from ebnn_drake.systems.vehicle_plant import VehiclePlant
from ebnn_drake.track import OvalTrack, unwrap_progress


def simulate_expert(config=None, duration_s=10.0, initial_state=None):
    """Drives the expert for duration_s, by default from the start line at
    ``config.initial_speed_mps`` (rest); returns a dict of results.

    Keys: ``times`` (n,), ``states`` (n, 7) logged every tick, ``solve_times_ms``, ``wall_s``,
    ``realtime_factor``, ``track``.
    """
    config = config or Config()
    track = OvalTrack(config.track)
    builder = DiagramBuilder()
    if initial_state is None:
        initial_state = track.start_state(config.initial_speed_mps)
    plant = builder.AddSystem(VehiclePlant(config.vehicle, initial_state))
    expert = add_mpc_ddp_expert(builder, plant, config, track)
    logger = LogVectorOutput(plant.get_output_port(), builder, TICK_S)
    simulator = Simulator(builder.Build())
    DdpSolver(config, track).solve(initial_state)  # Compiles (or loads) the numba code untimed.
    simulator.Initialize()
    start = time.perf_counter()
    simulator.AdvanceTo(duration_s)
    wall_s = time.perf_counter() - start
    log = logger.FindLog(simulator.get_context())
    return {"times": log.sample_times(), "states": log.data().T,
            "solve_times_ms": expert.solve_times_ms, "wall_s": wall_s,
            "realtime_factor": duration_s / wall_s, "track": track}


def measure_ddp_solve_ms(config=None, duration_s=20.0):
    """Solve wall times (ms) of the expert driving closed loop for duration_s of sim time.

    The first (cold-start) solve is dropped: it is not a steady-state tick.
    """
    return simulate_expert(config, duration_s)["solve_times_ms"][1:]


def summarize(result):
    """Mean speed (progress / time), RMS and max |e|, laps, and solve-time percentiles."""
    track, states, times = result["track"], result["states"], result["times"]
    s, e, _ = track.frenet(states)
    progress = unwrap_progress(s, track.lap_length) - s[0]
    solve = np.asarray(result["solve_times_ms"][1:])
    return {
        "laps": progress[-1] / track.lap_length, "mean_speed": progress[-1] / times[-1],
        "mean_vx": states[:, 4].mean(), "rms_e": np.sqrt(np.mean(e ** 2)),
        "max_abs_e": np.abs(e).max(), "on_track": np.all(np.abs(e) < track.half_width),
        "solve_ms_p50": np.percentile(solve, 50), "solve_ms_p99": np.percentile(solve, 99),
        "solve_ms_max": solve.max(), "realtime_factor": result["realtime_factor"]}


OVALS = [TrackConfig(), TrackConfig(10.0, 5.0, 2.5), TrackConfig(30.0, 10.0, 4.0),
         TrackConfig(20.0, 7.0, 3.0), TrackConfig(6.0, 5.0, 3.0)]


def main(laps=10):
    for oval in OVALS:
        config = dataclasses.replace(Config(), track=oval)
        duration = laps * OvalTrack(oval).lap_length / config.target_speed_mps
        stats = summarize(simulate_expert(config, duration))
        print(json.dumps({"oval": dataclasses.asdict(oval),
                          **{k: round(float(v), 4) for k, v in stats.items()}}), flush=True)


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:]))
