"""A drive from start to finish: build the world and a controller, simulate, write the results.

``drive()`` is ``ebnn-drake drive``. ``run_and_write()`` is its second half, for a builder that
already holds a world and a connected controller. The pieces are elsewhere: the wiring in
``builder``, the Simulator in ``simulation``, the summary and the files in ``results``.
"""

import numpy as np
from pydrake.geometry import StartMeshcat
from pydrake.systems.framework import DiagramBuilder

from ebnn_drake import builder as b
from ebnn_drake.results import finish
from ebnn_drake.simulation import simulate


def drive(config, controller="expert", laps=10, scenario="clean", out_dir="runs/drive",
          models_dir=None, selector_config=None, live=False, progress=True, replay=True,
          return_solve_times=False, max_time_s=None):
    """Builds the world plus a controller, drives `laps` (or until a crash or `max_time_s`),
    writes the results; returns the summary.

    `live` paces the simulation in real time for watching in Meshcat (URL printed).
    """
    builder = DiagramBuilder()
    world = b.add_world(builder, config, scenario)
    logged, system = b.add_controller(builder, world, controller, models_dir, selector_config)

    def solve_p50():
        solve_ms = getattr(system, "solve_times_ms", [])
        return {"expert_solve_ms_p50": float(np.median(solve_ms))} if len(solve_ms) else {}

    summary = run_and_write(builder, world, logged, controller, laps, out_dir, live, progress,
                            replay, max_time_s, extra=solve_p50)
    return (summary, list(getattr(system, "solve_times_ms", []))) if return_solve_times \
        else summary


def run_and_write(builder, world, logged, controller, laps, out_dir, live=False, progress=True,
                  replay=True, max_time_s=None, extra=dict):
    """The second half of a drive, for a builder holding a world and a connected controller:
    adds the logs (``logged``: name -> held output port, "control" the one driving) and
    Meshcat, builds, simulates and writes the results; returns the summary. ``extra()`` is
    called after the run for more summary entries."""
    logs = b.add_logs(builder, world, logged)
    meshcat = StartMeshcat() if (replay or live) else None
    if meshcat is not None:
        b.add_meshcat(builder, world, meshcat)
        if live:
            print(f"Meshcat: {meshcat.web_url()}", flush=True)
    diagram = builder.Build()
    simulator, outcome, wall_s, timed_s = simulate(diagram, world, laps, max_time_s, meshcat,
                                                   1.0 if live else 0.0, progress)
    return finish(out_dir, logs, simulator, outcome, world, controller, laps, wall_s, timed_s,
                  meshcat if replay else None, **extra())
