"""Running a diagram to the end of a drive and writing its results.

``drive()`` is what ``ebnn-drake drive`` and ``diagrams/expert_laps.py`` run; ``simulate()`` and
``write_results()`` are its two halves, for scripts that build their own diagram.
"""

import math
import os
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch
from pydrake.geometry import MeshcatVisualizer, Rgba, StartMeshcat
from pydrake.systems.analysis import Simulator, SimulatorStatus
from pydrake.systems.framework import DiagramBuilder
from tqdm import tqdm

from ebnn_drake import builder as b
from ebnn_drake.config import TICK_S, ConfigError
from ebnn_drake.files import write_json
from ebnn_drake.learning.inference import set_threads
from ebnn_drake.plots import plot_trajectory, plot_trajectory_by_learner, plot_variances, rgba_of
from ebnn_drake.systems.bnn_policy import OUTPUTS
from ebnn_drake.systems.min_variance_selector import FAIL_SAFE
from ebnn_drake.systems.vehicle_plant import NonFiniteControlError
from ebnn_drake.track import unwrap_progress

LEARNERS = ("gps", "left", "right")
# Torch threads for in-the-loop inference. Measured on 2 cores with the cpu-profile learners:
# all three at n_MC = 10 take 17 ms per tick with 2 threads, 24 ms with 1. But while another
# process keeps a core busy, 2 threads slow every small op down by 10x or more: pass 1 then.
INFERENCE_THREADS = min(2, os.cpu_count() or 1)
CONTROLLERS = ("expert", *LEARNERS, "ensemble")


class DriveError(RuntimeError):
    """A run could not go on (e.g. a non-finite control); the message names the cause."""


def producer_of(diagram, system, input_name):
    """'name' output 'port' of the system whose output feeds `system`'s input `input_name`."""
    port_index = system.GetInputPort(input_name).get_index()
    for (sink, index), (source, output) in diagram.connection_map().items():
        if sink is system and index == port_index:
            return f"{source.get_name()!r} (output {source.get_output_port(output).get_name()!r})"
    return "an unconnected port"


def simulate(diagram, world, laps, max_time_s=None, meshcat=None, realtime_rate=0.0,
             progress=True):
    """Runs until `laps` laps are done, the car leaves the track, or `max_time_s`.

    Returns (simulator, RunOutcome, wall seconds, simulated seconds timed). A non-finite control raises DriveError
    naming the system that produced it.
    """
    simulator = Simulator(diagram)
    simulator.set_target_realtime_rate(realtime_rate)
    monitor, outcome = world.lap_monitor.make_monitor(simulator.get_mutable_context(), laps)
    simulator.set_monitor(monitor)
    if max_time_s is None:  # Generous: half the target speed on average.
        max_time_s = laps * world.track.lap_length / (0.5 * world.config.target_speed_mps) + 5.0
    progress_port = world.lap_monitor.GetOutputPort("progress")
    monitor_context = world.lap_monitor.GetMyContextFromRoot(simulator.get_context())
    visualizer = _find_meshcat_visualizer(diagram) if meshcat is not None else None
    if visualizer is not None:
        visualizer.StartRecording(set_transforms_while_recording=realtime_rate > 0)
    try:
        simulator.Initialize()
        # The first tick compiles and warms up (numba, VTK); it is not part of the rate.
        simulator.AdvanceTo(TICK_S)
        start, start_time = time.perf_counter(), simulator.get_context().get_time()
        with tqdm(total=laps, unit="lap", disable=not progress, desc="driving", mininterval=2.0,
                  bar_format="{l_bar}{bar}| {n:.2f}/{total} laps [{elapsed}<{remaining}]") as bar:
            while simulator.get_context().get_time() < max_time_s:
                status = simulator.AdvanceTo(
                    min(simulator.get_context().get_time() + 1.0, max_time_s))
                bar.update(min(progress_port.Eval(monitor_context)[0], laps) - bar.n)
                if status.reason() == SimulatorStatus.ReturnReason.kReachedTerminationCondition:
                    break
    except NonFiniteControlError as e:
        source = producer_of(diagram, world.plant, "control")
        raise DriveError(f"{e}; it was produced by {source}") from None
    wall = time.perf_counter() - start
    timed = simulator.get_context().get_time() - start_time
    if visualizer is not None:
        visualizer.StopRecording()
        visualizer.PublishRecording()
    return simulator, outcome, wall, timed


def _find_meshcat_visualizer(diagram):
    return next((s for s in diagram.GetSystems() if isinstance(s, MeshcatVisualizer)), None)


def tick_logs(logs, root_context):
    """Arrays sampled at the 20 Hz ticks: {'time', name: (ticks, size)}.

    A log sink publishes before the discrete updates of its tick, so a controller's output
    logged at tick k is what it applied over [t_(k-1), t_k). This shifts those (logs.controls)
    by one so that row k holds the sensors read at t_k and the control applied over
    [t_k, t_(k+1)); the last row's control, not yet computed when the run ended, is NaN.
    """
    arrays = {}
    for name, sink in logs.vectors.items():
        log = sink.FindLog(root_context)
        data = log.data().T
        if name in logs.controls:
            data = np.vstack([data[1:], np.full((1, data.shape[1]), np.nan)])
        arrays[name] = data
        arrays["time"] = log.sample_times()
    return arrays


def summarize(arrays, world, outcome, controller, wall_s, timed_s):
    """The summary.json dictionary of a run."""
    track, config = world.track, world.config
    state, frenet = arrays["state"], arrays["frenet"]
    distance = unwrap_progress(frenet[:, 0], track.lap_length)
    laps_done = math.floor(distance[-1] / track.lap_length + 1e-9) if len(distance) else 0
    crossings = np.interp(np.arange(1, laps_done + 1) * track.lap_length, distance,
                          arrays["time"])
    lateral = frenet[:, 1]
    return {
        "controller": controller,
        "scenario": world.scenario.name,
        "laps_target": None,
        "laps_completed": laps_done,
        "crashed": bool(outcome.crashed),
        "crash_time_s": outcome.crash_time_s,
        "crash_position_m": outcome.crash_position,
        "lap_times_s": np.diff(np.concatenate([[0.0], crossings])).round(3).tolist(),
        "mean_speed_mps": float(np.mean(state[:, 4])),
        "rms_lateral_error_m": float(np.sqrt(np.mean(lateral ** 2))),
        "max_abs_lateral_error_m": float(np.max(np.abs(lateral))),
        "sim_time_s": float(arrays["time"][-1] + TICK_S) if len(arrays["time"]) else 0.0,
        "wall_time_s": float(wall_s),
        # Simulated / wall seconds after the first (warm-up) tick.
        "realtime_factor": float(timed_s / wall_s) if wall_s > 0 else None,
        "target_speed_mps": config.target_speed_mps,
        "seed": config.seed,
        "track": asdict(config.track),
        "fault_windows": [asdict(w) for w in world.scenario.windows],
    }


def logged_learners(arrays):
    """The learners whose outputs a run logged, in LEARNERS order."""
    return [n for n in LEARNERS if f"{n}_variance" in arrays]


def learner_usage(arrays, world, names):
    """Percent of ticks each learner drove (overall and per lap block of the scenario) and
    the number of switches, from an ensemble run's ``selected`` log."""
    selected = arrays["selected"][:-1, 0]  # The last row was never decided.
    lap = np.floor(unwrap_progress(arrays["frenet"][:-1, 0], world.track.lap_length)
                   / world.track.lap_length) + 1  # 1-based, as the paper counts laps.

    def shares(mask):
        picked = selected[mask]
        return {name: round(100 * float(np.mean(picked == i)), 2) if picked.size else None
                for i, name in [*enumerate(names), (FAIL_SAFE, "fail_safe")]}

    blocks = [{"laps": [first, last], "faulted": sorted(sensors),
               "ticks": int(np.count_nonzero(in_block)), "usage": shares(in_block)}
              for first, last, sensors in world.scenario.lap_blocks()
              for in_block in [(lap >= first) & (lap <= last)]]
    return {"usage": {"overall": shares(np.ones_like(selected, bool)), "blocks": blocks},
            "switches": int(np.count_nonzero(np.diff(selected)))}


def write_results(out_dir, arrays, summary, world, meshcat=None):
    """Writes log.npz, trajectory.png, (with meshcat) replay.html and, last, summary.json: a
    directory with a summary.json is a finished run (ebnn-drake reproduce resumes on that)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out / "log.npz", **arrays)
    title = (f"{summary['controller']} on {summary['scenario']}: {summary['laps_completed']} laps"
             + (f", crashed at t={summary['crash_time_s']:.1f} s" if summary["crashed"] else ""))
    if "selected" in arrays:
        plot_trajectory_by_learner(out / "trajectory.png", world.track, arrays["state"][:, :2],
                                   arrays["selected"][:, 0], logged_learners(arrays), title,
                                   summary["crash_position_m"])
    else:
        plot_trajectory(out / "trajectory.png", world.track, arrays["state"][:, :2],
                        arrays["state"][:, 4], title, summary["crash_position_m"])
    variances = {n: arrays[f"{n}_variance"][:, 0] for n in logged_learners(arrays)}
    if variances:
        plot_variances(out / "variance.png", arrays["time"], variances,
                       {n: arrays[f"{n}_fault_present"][:, 0] > 0 for n in variances}, title)
    if meshcat is not None:
        add_trail(meshcat, arrays, summary["controller"])
        # The replay opens on the whole oval, seen from behind the start line and above.
        extent = world.track.half_length + world.track.radius
        meshcat.SetCameraPose([0.0, -1.2 * extent, 0.9 * extent], [0.0, 0.0, 0.0])
        meshcat.SetProperty("/Grid", "visible", False)
        (out / "replay.html").write_text(meshcat.StaticHtml())
    write_json(out / "summary.json", summary)
    return out


def add_trail(meshcat, arrays, controller):
    """Draws the driven path in Meshcat under /trail/<learner>, 5 cm above the ground, coloured
    by the learner driving each tick (one colour for a single controller)."""
    xy = arrays["state"][:, :2]
    driver = (arrays["selected"][:-1, 0] if "selected" in arrays
              else np.zeros(len(xy) - 1))
    labels = logged_learners(arrays) if "selected" in arrays else [controller]
    for index, name in [*enumerate(labels), (FAIL_SAFE, "fail_safe")]:
        segments = np.flatnonzero(driver == index)
        if segments.size:
            ends = [np.vstack([xy[segments + k].T, np.full(segments.size, 0.05)]) for k in (0, 1)]
            meshcat.SetLineSegments(f"/trail/{name}", *ends, 3.0, Rgba(*rgba_of(name), 1.0))


def finish(out_dir, logs, run, world, controller, laps, meshcat=None, **extra):
    """Turns a finished simulate() into summary.json (plus `extra` entries) and the other
    outputs; returns the summary."""
    simulator, outcome, wall_s, timed_s = run
    arrays = tick_logs(logs, simulator.get_context())
    summary = summarize(arrays, world, outcome, controller, wall_s, timed_s)
    summary.update(laps_target=laps, **extra)
    if "selected" in arrays:
        summary.update(learner_usage(arrays, world, logged_learners(arrays)))
    write_results(out_dir, arrays, summary, world, meshcat)
    return summary


def load_models(models_dir, learners):
    """{learner: model} from ``models_dir/<learner>/checkpoint.pt`` (see ebnn-drake train), or
    from ``models_dir[learner]/checkpoint.pt`` where ``models_dir`` maps learners to
    directories."""
    from ebnn_drake.learning.checkpoint import load_policy
    if models_dir is None:
        raise ConfigError("a learner controller needs --models DIR (the output of "
                          "`ebnn-drake train --learner all --out DIR`)")
    directory = models_dir.get if isinstance(models_dir, dict) else (
        lambda learner: Path(models_dir) / learner)
    return {learner: load_policy(Path(directory(learner)) / "checkpoint.pt")
            for learner in learners}


def add_controller(builder, world, controller, models_dir=None, selector_config=None, n_mc=10,
                   inference_threads=INFERENCE_THREADS):
    """Adds the named controller and connects it to the plant. Returns (the held outputs to
    log, dict name -> port, with "control" the one driving the plant; the main system)."""
    if controller not in CONTROLLERS:
        raise ConfigError(f"unknown controller {controller!r}; choose from {CONTROLLERS}")
    if controller != "expert":
        set_threads(inference_threads)
        torch.manual_seed(world.config.seed)  # The dropout masks: a seeded run repeats.
    if controller == "expert":
        system = b.add_expert(builder, world)
        logged = {"control": system.GetOutputPort("control")}
    elif controller == "ensemble":
        policies, system = b.add_ensemble(builder, world, load_models(models_dir, LEARNERS),
                                          selector_config, n_mc)
        logged = {"control": system.GetOutputPort("control"),
                  "selected": system.GetOutputPort("selected")}
        for learner, policy in policies.items():
            logged.update({f"{learner}_{name}": policy.GetOutputPort(name) for name in OUTPUTS})
    else:
        model = load_models(models_dir, [controller])[controller]
        system = b.add_policy(builder, world, controller, model, n_mc)
        logged = {"control": system.GetOutputPort("u"),
                  **{f"{controller}_{name}": system.GetOutputPort(name) for name in OUTPUTS}}
    b.connect_controller(builder, world, logged["control"])
    return logged, system


def drive(config, controller="expert", laps=10, scenario="clean", out_dir="runs/drive",
          models_dir=None, selector_config=None, live=False, progress=True, replay=True,
          return_solve_times=False, max_time_s=None):
    """Builds the world plus a controller, drives `laps` (or until a crash or `max_time_s`),
    writes the results; returns the summary.

    `live` paces the simulation in real time for watching in Meshcat (URL printed).
    """
    builder = DiagramBuilder()
    world = b.add_world(builder, config, scenario)
    logged, system = add_controller(builder, world, controller, models_dir, selector_config)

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
    run = simulate(diagram, world, laps, max_time_s, meshcat, 1.0 if live else 0.0, progress)
    return finish(out_dir, logs, run, world, controller, laps, meshcat if replay else None,
                  **extra())
