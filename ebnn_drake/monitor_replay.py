"""Would another GpsInnovationMonitor setting have changed these drives? The monitor replayed
on a drive's logged fixes and applied controls (``log.npz``), with the defaults and with the
settings given, JSON on stdout:

    python -m ebnn_drake.monitor_replay 'runs/campaigns/X/drives/*/*/*/log.npz' \\
        gps_max_velocity_innovation_mps=0.1

The monitor is deterministic, so where no flag changes, a drive with the new setting is the
drive logged, tick for tick (its other output, the speed, follows from the same flags), as
long as the default replay is the loop: each drive's ``replays_log`` says whether its
replayed flags are the logged ones (not, before 2b9d727, on drives where a camera's frame
flag changed while the GPS monitor dead-reckoned: docs/design.md §6).

    python -m ebnn_drake.monitor_replay --clean runs/datasets/expert100_launches [key=value]

replays it on every episode of a collected dataset instead (its fixes and executed controls,
each episode from its start) and counts the flags: the data is clean, so each is a false
alarm. Its episodes are seeded apart, so their sensor noise is independent draws, where the
drives of a campaign with one drive seed share theirs tick for tick.

    python -m ebnn_drake.monitor_replay --noise-sweep [key=value]

replays it on synthetic streams instead: the model car at 5 m/s in a gentle turn, the default
GPS noise, and the NOISE fault at a range of position stds (the yaw's in the default
GpsConfig's proportion) from 15 s to 25 s of 30 s, 20 seeds each; per std, with the
defaults and with the settings given, the share of the fault's material ticks (as the
campaigns count them) not flagged and the share of the 5 s after the fault flagged.

    python -m ebnn_drake.monitor_replay --departure 'runs/campaigns/X/drives/**/log.npz' \
        departure_grip_fraction=0

replays the TrackDepartureMonitor instead, on the GPS monitor's estimate (default settings)
through each drive's fixes and controls on the drive's own track, with the defaults and with
the settings given: where its flags do not change, the drive is the same with the setting up
to the first tick they do.

    python -m ebnn_drake.monitor_replay --estimate-error 'runs/campaigns/X/drives/**/log.npz' \
        [key=value]

replays it with the settings given and measures how far its ``estimate`` (which the
TrackDepartureMonitor reads) is from the car's logged state, by the time since the last
passed fix: how long a dead-reckoned estimate can be trusted.

    python -m ebnn_drake.monitor_replay --cross-check 'runs/campaigns/X/drives/**/log.npz' 3.0

replays the LearnerCrossCheck at that many sigmas on each drive's logged learner outputs,
the learners the selector did not trust counting as flagged (drives logged without the
cross-check): on ticks with no fault scheduled on any sensor, a trusted learner's largest
disagreement and how often it is flagged (false alarms of the cross-check); per learner and
fault on its own sensor the material ticks, those the learner drove and those of these the
cross-check would have flagged; and the drives in
which it would have passed over the learner driving, from which tick (``drives_changed``:
the others are the same drives with it, tick for tick). A flag changes the drive from its
first such tick on, so the counts after it are what it sees, not a drive.
"""

import glob
import itertools
import json
import sys
from pathlib import Path

import numpy as np

from ebnn_drake.campaign_metrics import MATERIAL_DEVIATION, fault_codes
from ebnn_drake.config import TICK_S, GpsConfig, MonitorConfig, TrackConfig
from ebnn_drake.dynamics import vehicle_params, vehicle_step
from ebnn_drake.fault_effects import gps_noise
from ebnn_drake.faults import SENSORS, fault_name
from ebnn_drake.files import read_json
from ebnn_drake.learning.dataset import open_dataset
from ebnn_drake.results import logged_learners
from ebnn_drake.systems.gps_innovation_monitor import SUBSTEPS, GpsInnovationMonitor
from ebnn_drake.systems.gps_sensor import fault_deviation
from ebnn_drake.systems.learner_cross_check import disagreement
from ebnn_drake.systems.min_variance_selector import SelectorConfig
from ebnn_drake.systems.track_departure_monitor import TrackDepartureMonitor
from ebnn_drake.track import OvalTrack


def replay(gps, control, gps_config=None, estimates=False, **settings):
    """The monitor's ``suspect`` flags over ``gps`` (N, 7); ``control`` (N, 2) is the control
    logged on each tick, applied over the next one; ``gps_config`` the GPS's (default: the
    noisy default GpsConfig). With ``estimates`` also its ``estimate`` on each tick (N, 7)."""
    monitor = GpsInnovationMonitor(MonitorConfig(enabled=True, **settings),
                                   gps_config=gps_config)
    context = monitor.CreateDefaultContext()
    flags, estimate = np.empty(len(gps)), np.full((len(gps), len(gps[0])), np.nan)
    for k, fix in enumerate(gps):
        context.SetTime(k * TICK_S)
        monitor.GetInputPort("gps").FixValue(context, fix)
        monitor.GetInputPort("control").FixValue(context, control[k - 1] if k else np.zeros(2))
        context.SetDiscreteState(monitor.EvalUniquePeriodicDiscreteUpdate(context).value())
        flags[k] = monitor.GetOutputPort("suspect").Eval(context)[0]
        estimate[k] = monitor.GetOutputPort("estimate").Eval(context)
    return (flags, estimate) if estimates else flags


NOISE_SWEEP_STDS_M = (0.05, 0.1, 0.2, 0.3, 0.5, 1.0)


GENTLE_TURN = np.array([0.1, 0.05])  # Steering, throttle: a gentle left turn at about 5 m/s.


def model_car(ticks, speed=5.0, control=GENTLE_TURN):
    """(ticks, 7): the model car's states, tick by tick, from the origin heading along x at
    ``speed`` under a constant ``control``."""
    states = [np.array([0.0, 0.0, 0.0, 0.0, speed, 0.0, 0.0])]
    for _ in range(ticks - 1):
        states.append(vehicle_step(states[-1][None], control[None], vehicle_params(), TICK_S,
                                   SUBSTEPS)[0])
    return np.array(states)


def noise_sweep(seeds=20, stds_m=NOISE_SWEEP_STDS_M, **settings):
    """{std: {"default": ..., "settings": ...}}, each {"missed_pct", "after_pct"}: the
    monitor on synthetic noise faults (see the module's doc)."""
    ticks, on, off = 600, 300, 500
    control, truth, gps = GENTLE_TURN, model_car(ticks), GpsConfig()
    clean_std = np.array([gps.position_noise_m] * 2 + [gps.yaw_noise_rad, 0.0]
                         + [gps.velocity_noise_mps] * 2 + [gps.yaw_rate_noise_radps])
    out = {}
    for std in stds_m:
        fault = GpsConfig(noise_position_std_m=std,
                          noise_yaw_std_rad=std * gps.noise_yaw_std_rad / gps.noise_position_std_m)
        counts = {"default": np.zeros(3), "settings": np.zeros(3)}
        for seed in range(seeds):
            rng = np.random.default_rng(seed)
            fixes = truth + clean_std * rng.standard_normal(truth.shape)
            fixes[on:off] = [gps_noise(f, fault, rng.standard_normal(3)) for f in fixes[on:off]]
            material = np.zeros(ticks, dtype=bool)
            material[on:off] = [fault_deviation(f, t, gps) > MATERIAL_DEVIATION["gps"]
                                for f, t in zip(fixes[on:off], truth[on:off])]
            for name, kwargs in (("default", {}), ("settings", settings)):
                flags = replay(fixes, np.tile(control, (ticks, 1)), **kwargs) > 0.5
                counts[name] += [(material & ~flags).sum(), material.sum(), flags[off:].sum()]
        out[std] = {name: {"missed_pct": round(100 * c[0] / c[1], 2),
                           "after_pct": round(100 * c[2] / (seeds * (ticks - off)), 2)}
                    for name, c in counts.items()}
    return out


def departure_flags(estimate, track_config, **settings):
    """Whether the TrackDepartureMonitor acts on the car (N,): ``departing`` (the stop) or
    ``too_fast`` (with departure_grip_action "brake", the brake; under "stop" a part of
    ``departing``), on each of the GPS monitor's estimates (N, 7; replay(...,
    estimates=True) of a drive's fixes and controls), on ``track_config``'s track."""
    monitor = TrackDepartureMonitor(OvalTrack(track_config), MonitorConfig(**settings))
    context = monitor.CreateDefaultContext()
    flags = np.zeros(len(estimate))
    for k, state in enumerate(estimate):
        monitor.GetInputPort("estimate").FixValue(context, state)
        flags[k] = max(monitor.GetOutputPort(name).Eval(context)[0]
                       for name in ("departing", "too_fast"))
    return flags


def clean_flags(dataset_dir, **settings):
    """The monitor's flags over each episode of a collected dataset: {"episodes", "ticks",
    "flagged", "flagged_ticks": {episode: [tick, ...]}} (only episodes with a flag)."""
    data = open_dataset(dataset_dir).load(["gps", "executed", "episode"])
    out = {"episodes": 0, "ticks": 0, "flagged": 0, "flagged_ticks": {}}
    for episode in np.unique(data["episode"]):
        rows = data["episode"] == episode
        flags = replay(data["gps"][rows].astype(float), data["executed"][rows].astype(float),
                       **settings)
        out["episodes"] += 1
        out["ticks"] += int(rows.sum())
        out["flagged"] += int(flags.sum())
        if flags.any():
            out["flagged_ticks"][int(episode)] = np.flatnonzero(flags).tolist()
    return out


ESTIMATE_AGES_S = (0.0, 0.5, 1.0, 2.0, 5.0, np.inf)


def estimate_errors(paths, **settings):
    """How far the GPS monitor's estimate (replayed with ``settings`` on each drive's fixes
    and controls) is from the car's logged state, by the time since the last passed fix:
    per age bucket (s) the ticks, the median and largest position error (m) and the largest
    yaw error (rad), and the drive of the largest position error."""
    rows = []
    for path in paths:
        log = dict(np.load(path))
        flags, estimate = replay(log["gps"], log["control"], estimates=True, **settings)
        passed = np.flatnonzero(flags < 0.5)
        last = passed[np.maximum(np.searchsorted(passed, np.arange(len(flags)), "right") - 1, 0)]
        finite = np.isfinite(estimate[:, 0]) & (np.arange(len(flags)) >= passed.min(initial=0))
        error = np.hypot(*(estimate[:, :2] - log["state"][:, :2]).T)
        yaw = np.abs(np.angle(np.exp(1j * (estimate[:, 2] - log["state"][:, 2]))))
        age = (np.arange(len(flags)) - last) * TICK_S
        rows += [(a, e, y, path) for a, e, y in zip(age[finite], error[finite], yaw[finite])]
    ages, errors, yaws = (np.array([r[i] for r in rows]) for i in range(3))
    out = {}
    for low, high in itertools.pairwise(ESTIMATE_AGES_S):
        cell = (ages >= low) & (ages < high)
        if cell.any():
            worst = np.flatnonzero(cell)[np.argmax(errors[cell])]
            out[f"{low:g}-{high:g} s"] = {
                "ticks": int(cell.sum()), "median_m": round(float(np.median(errors[cell])), 4),
                "max_m": round(float(errors[worst]), 4),
                "max_yaw_rad": round(float(yaws[cell].max()), 4), "worst": rows[worst][3]}
    return {"settings": settings, "drives": len(paths), "by_age": out}


def cross_check_scores(arrays, sigmas):
    """(ticks, learners): the LearnerCrossCheck's disagreement on each logged tick, the
    learners the selector did not trust counting as flagged."""
    n, learners = len(arrays["time"]) - 1, logged_learners(arrays)
    config = SelectorConfig(cross_check_sigmas=sigmas)
    u, var, trusted = (np.stack([arrays[f"{x}_{name}"][:n] for x in learners], axis=1)
                       for name in ("control", "variance", "trusted"))
    return np.array([disagreement(u[k], var[k], trusted[k, :, 0] < 0.5, config,
                                  np.full(len(learners), np.inf)) for k in range(n)])


def cross_check_replay(paths, sigmas):
    clean_max, clean_ticks, clean_flags, faults, changed = 0.0, 0, 0, {}, []
    for path in paths:
        arrays = dict(np.load(path))
        n, learners = len(arrays["time"]) - 1, logged_learners(arrays)
        score, selected = cross_check_scores(arrays, sigmas), arrays["selected"][:n, 0].astype(int)
        clean = np.all([arrays[f"{s}_fault"][:n, 0] == 0 for s in SENSORS], axis=0)
        # A clean tick's score where the selector trusted the learner: a flag would be new.
        trusted = np.stack([arrays[f"{x}_trusted"][:n, 0] > 0.5 for x in learners], axis=1)
        clean_score = score[clean[:, None] & trusted]
        clean_ticks += int(clean.sum())
        clean_max = max(clean_max, float(clean_score.max(initial=0.0)))
        clean_flags += int((clean_score > sigmas).sum())
        hit = np.flatnonzero((selected >= 0) & (score[np.arange(n), np.maximum(selected, 0)]
                                                > sigmas))
        if hit.size:  # It would pass over the learner driving: the drive changes here.
            changed.append({"log": path, "first_changed_tick": int(hit[0])})
        for i, learner in enumerate(learners):
            codes = fault_codes(arrays, learner, n)
            for code in np.unique(codes[codes > 0]):
                cell = faults.setdefault(f"{learner} {fault_name(learner, code)}",
                                         {"material": 0, "driven": 0, "driven_flagged": 0})
                driven = (codes == code) & (selected == i)
                cell["material"] += int((codes == code).sum())
                cell["driven"] += int(driven.sum())
                cell["driven_flagged"] += int((driven & (score[:, i] > sigmas)).sum())
    return {"sigmas": sigmas, "drives": len(paths), "clean_ticks": clean_ticks,
            "clean_largest_disagreement": round(clean_max, 3), "clean_flags": clean_flags,
            "drives_changed": changed, "faults": dict(sorted(faults.items()))}


def _settings(assignments):
    settings = {}
    for item in assignments:
        name, _, value = item.partition("=")
        kind = type(getattr(MonitorConfig(), name))
        if kind is bool and value.lower() not in ("true", "false"):
            raise SystemExit(f"{name} is true or false, got {value!r}")
        settings[name] = value.lower() == "true" if kind is bool else kind(value)
    return settings


def main(argv):
    if argv[:1] == ["--cross-check"]:
        paths = sorted(glob.glob(argv[1], recursive=True))
        print(json.dumps(cross_check_replay(paths, float(argv[2])), indent=1))
        return
    if argv[:1] == ["--estimate-error"]:
        paths = sorted(glob.glob(argv[1], recursive=True))
        print(json.dumps(estimate_errors(paths, **_settings(argv[2:])), indent=1))
        return
    if argv[:1] == ["--noise-sweep"]:
        settings = _settings(argv[1:])
        print(json.dumps({"settings": settings, "stds_m": noise_sweep(**settings)}, indent=1))
        return
    if argv[:1] == ["--clean"]:
        settings = _settings(argv[2:])
        print(json.dumps({"settings": settings, **clean_flags(argv[1], **settings)}, indent=1))
        return
    departure = argv[:1] == ["--departure"]
    pattern, settings = argv[departure], _settings(argv[departure + 1:])
    rows = []
    for path in sorted(glob.glob(pattern, recursive=True)):
        log = dict(np.load(path))
        if departure:
            track = TrackConfig(**read_json(Path(path).with_name("summary.json"))["track"])
            _, estimate = replay(log["gps"], log["control"], estimates=True)
            before = departure_flags(estimate, track)
            after = departure_flags(estimate, track, **settings)
        else:
            before = replay(log["gps"], log["control"])
            after = replay(log["gps"], log["control"], **settings)
        changed = np.flatnonzero(before != after)
        logged = log.get("departing" if departure else "gps_suspect")
        if departure and logged is not None and "too_fast" in log:
            logged = np.maximum(logged, log["too_fast"])
        rows.append({"log": path, "flagged_default": int(before.sum()),
                     "flagged_with_settings": int(after.sum()),
                     "changed_ticks": len(changed),
                     "first_changed_tick": int(changed[0]) if changed.size else None,
                     # Whether the default replay is the loop (the last row logs no flag).
                     "replays_log": None if logged is None else bool(np.array_equal(
                         before[:-1] > 0.5, logged[:-1, 0] > 0.5))})
    print(json.dumps({"settings": settings, "drives": len(rows),
                      "drives_changed": sum(r["changed_ticks"] > 0 for r in rows),
                      "per_drive": rows}, indent=1))


if __name__ == "__main__":
    main(sys.argv[1:])
