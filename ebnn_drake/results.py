"""What a finished drive leaves: summary.json (with learner usage for the ensemble), log.npz,
the figures and the Meshcat replay."""

import math
from dataclasses import asdict
from pathlib import Path

import numpy as np
from pydrake.geometry import Rgba

from ebnn_drake.config import LEARNERS, TICK_S
from ebnn_drake.files import write_json
from ebnn_drake.plots import plot_trajectory, plot_trajectory_by_learner, plot_variances, rgba_of
from ebnn_drake.simulation import tick_logs
from ebnn_drake.systems.min_variance_selector import FAIL_SAFE, drivers
from ebnn_drake.track import lap_numbers, unwrap_progress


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


def mean_lap_time_s(summary):
    """The mean of a summary's lap times; None before the first lap."""
    lap_times = summary["lap_times_s"]
    return float(np.mean(lap_times)) if lap_times else None


def logged_learners(arrays):
    """The learners whose outputs a run logged, in LEARNERS order."""
    return [n for n in LEARNERS if f"{n}_variance" in arrays]


def learner_usage(arrays, world, names):
    """Percent of ticks each learner drove (overall and per lap block of the scenario) and
    the number of switches, from an ensemble run's ``selected`` log."""
    selected = arrays["selected"][:-1, 0]  # The last row was never decided.
    lap = lap_numbers(arrays["frenet"][:-1, 0], world.track.lap_length)

    def shares(mask):
        picked = selected[mask]
        return {name: round(100 * float(np.mean(picked == i)), 2) if picked.size else None
                for i, name in drivers(names)}

    blocks = [{"laps": [first, last], "faulted": sorted(sensors),
               "ticks": int(np.count_nonzero(in_block)), "usage": shares(in_block)}
              for first, last, sensors in world.scenario.lap_blocks()
              for in_block in [(lap >= first) & (lap <= last)]]
    return {"usage": {"overall": shares(np.ones_like(selected, bool)), "blocks": blocks},
            "switches": int(np.count_nonzero(np.diff(selected)))}


STOPPED_MPS = 0.1  # Below this speed the car counts as standing still.


def standing(arrays):
    """(ticks,) bool per logged tick but the last (never decided): the car stood still."""
    return np.hypot(*arrays["state"][:-1, 4:6].T) < STOPPED_MPS


def fail_safe_record(arrays):
    """From an ensemble run's log: ticks in the fail-safe stop, when it first engaged, and
    whether (and when first) the car stood still in it, on the track (leaving the track
    ends a run)."""
    engaged = arrays["selected"][:-1, 0] == FAIL_SAFE
    time = arrays["time"][:-1]
    stopped = engaged & standing(arrays)
    first = lambda mask: float(time[mask][0]) if mask.any() else None
    return {"fail_safe_ticks": int(engaged.sum()), "fail_safe_engaged_s": first(engaged),
            "stopped_safely": bool(stopped.any()), "stopped_at_s": first(stopped)}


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
    for index, name in drivers(labels):
        segments = np.flatnonzero(driver == index)
        if segments.size:
            ends = [np.vstack([xy[segments + k].T, np.full(segments.size, 0.05)]) for k in (0, 1)]
            meshcat.SetLineSegments(f"/trail/{name}", *ends, 3.0, Rgba(*rgba_of(name), 1.0))


def finish(out_dir, logs, simulator, outcome, world, controller, laps, wall_s, timed_s,
           meshcat=None, **extra):
    """Turns a finished simulation (its logs, Simulator, RunOutcome and the wall and simulated
    seconds it was timed over) into summary.json (plus `extra` entries) and the other
    outputs; returns the summary."""
    arrays = tick_logs(logs, simulator.get_context())
    summary = summarize(arrays, world, outcome, controller, wall_s, timed_s)
    summary.update(laps_target=laps, **extra)
    if "selected" in arrays:
        summary.update(learner_usage(arrays, world, logged_learners(arrays)),
                       **fail_safe_record(arrays))
    write_results(out_dir, arrays, summary, world, meshcat)
    return summary
