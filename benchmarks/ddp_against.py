"""The DDP solver of this checkout against the one at an earlier commit, in alternating
rounds of the same run, JSON on stdout: ``python benchmarks/ddp_against.py REV [ROUNDS]``.

Each round drives ``SOLVES`` warm solves along a lap at speed (as ``bench``'s
``ddp_breakdown``) with each solver; beside the times it reports how far the two solvers'
controls, and a 40 s closed loop from rest under each (the plant's RK4, 4 sub-steps), part.
The earlier ``ddp.py`` is loaded from git beside this checkout's dynamics, so it must use the
same dynamics API.
"""

import importlib.util
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from ebnn_drake import ddp
from ebnn_drake.bench import machine
from ebnn_drake.config import TICK_S, Config
from ebnn_drake.dynamics import vehicle_params, vehicle_step

SOLVES = 400


def solver_module(rev):
    source = subprocess.run(["git", "show", f"{rev}:ebnn_drake/ddp.py"], check=True,
                            capture_output=True, text=True).stdout
    path = Path(tempfile.mkdtemp()) / f"ddp_{rev}.py"
    path.write_text(source)
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def along_a_lap(module, config, solves=SOLVES):
    solver = module.DdpSolver(config)
    x = solver.track.start_state(config.target_speed_mps)
    solver.solve(x)
    times, controls = [], []
    for _ in range(solves):
        x = solver.plan.states[1]
        start = time.perf_counter()
        controls.append(solver.solve(x))
        times.append(1e3 * (time.perf_counter() - start))
    return np.array(times), np.array(controls)


def closed_loop(module, config, ticks=800):
    solver, params = module.DdpSolver(config), vehicle_params(config.vehicle)
    x, states = solver.track.start_state(0.0), []
    for _ in range(ticks):
        x = vehicle_step(x[None], solver.solve(x)[None], params, TICK_S, 4)[0]
        states.append(x)
    return np.array(states)


if __name__ == "__main__":
    rev, rounds = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 3
    config = Config()
    solvers = {rev: solver_module(rev), "this checkout": ddp}
    for module in solvers.values():
        along_a_lap(module, config, 5)  # Compile.
    p50 = {name: [] for name in solvers}
    for _ in range(rounds):
        for name, module in solvers.items():
            times, controls = along_a_lap(module, config)
            p50[name].append(float(np.percentile(times, 50)))
    (_, before), (_, after) = (along_a_lap(m, config) for m in solvers.values())
    paths = [closed_loop(m, config) for m in solvers.values()]
    print(json.dumps({
        "machine": machine(), "against": rev, "solves_per_round": SOLVES,
        "solve_ms_p50_per_round": p50,
        "ratio_of_medians": float(np.median(p50[rev]) / np.median(p50["this checkout"])),
        "max_control_difference": float(np.abs(before - after).max()),
        "closed_loop_40s_max_position_difference_m": float(
            np.abs(paths[0][:, :2] - paths[1][:, :2]).max()),
    }, indent=1))
