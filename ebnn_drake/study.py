"""The study of the paper (§V): what runs, and what passes.

The experiments (docs/design.md §7), each one drive into ``out_dir/runs/<name>``:

1. ``alone_clean_<learner>``: each learner alone, clean, ``laps`` laps; a pass is no crash.
2. ``alone_corrupted_<learner>_<trial>``: each learner alone, its sensor corrupted after
   CORRUPTION_LAPS clean laps (the ``<sensor>_after_4`` scenarios), ``corrupted_trials`` seeds;
   a pass is a crash within CRASH_WITHIN_LAPS laps of the corruption in at least
   PROMPT_CRASH_FRACTION of the trials.
3. ``ensemble_clean`` beside ``expert_clean``: the ensemble's mean lap time within
   LAP_TIME_TOLERANCE of the expert's and its RMS lateral error at most RMS_LATERAL_RATIO_MAX
   times the expert's, without a crash.
4. ``ensemble_paper_<trial>``: the 17-lap paper schedule (or ``ensemble_scenario``),
   ``ensemble_trials`` seeds, Table I; a pass is every lap without a crash and no corrupted
   learner used more than when clean, each of the four drops judged against the spread of
   the clean lap blocks (:func:`usage_drops`: shown, within the clean spread, or reversed).

:func:`evaluate` applies these rules to the runs' summaries; ``study_report`` writes them up
and ``reproduce`` runs the whole study.
"""

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_load_typed
from scipy import stats

from ebnn_drake.config import LEARNERS, YAML_ERRORS, ConfigError
from ebnn_drake.faults import load_scenario
from ebnn_drake.files import read_json, shown
from ebnn_drake.learning.train import LEARNER_DEFAULTS
from ebnn_drake.results import mean_lap_time_s

# Paper Table I (usage %, GPS / left / right) by the sensors faulted in the lap block.
PAPER_TABLE_I = {(): (73.4, 13.9, 12.7), ("gps",): (22.7, 42.7, 34.6),
                 ("left",): (72.5, 10.0, 17.5), ("left", "right"): (83.6, 8.1, 8.3)}
BLOCK_NAMES = {(): "clean", ("gps",): "GPS noise", ("left",): "left-camera noise",
               ("left", "right"): "both cameras"}

# The pass rules (see the module docstring), for the checks and the report alike.
CORRUPTION_LAPS = 4            # Clean laps before the fault in the *_after_4 scenarios.
CRASH_WITHIN_LAPS = 2          # Experiment 2: a prompt crash is within this many laps of it,
PROMPT_CRASH_FRACTION = 0.9    # in at least this fraction of the trials.
LAP_TIME_TOLERANCE = 0.10      # Experiment 3: |ensemble / expert mean lap time - 1| at most.
RMS_LATERAL_RATIO_MAX = 2.0    # Experiment 3: ensemble / expert RMS lateral error at most.
DROP_CONFIDENCE = 0.95         # Experiment 4: the clean blocks' prediction interval.


@dataclass
class StudyConfig:
    """What ``reproduce`` runs; load overrides from YAML with :func:`load_study_config`."""

    profile: str = "cpu"
    collect_laps: int = 100
    recovery_std: float = 0.15
    random_start: bool = True      # See collect.collect.
    # One lap per episode: 100 standing starts, off the line and turned within these bounds
    # (lateral m, heading rad; collect.collect), so that the learners see launches from rest
    # in every state (docs/design.md §8).
    laps_per_shard: int = 1
    start_offset: list[float] = field(default_factory=lambda: [0.5, 0.35])
    # Each episode on its own oval within [straight min, max, radius min, max, width min, max]
    # m (collect.collect); empty: the config's oval, the paper's. The default learners'
    # recipe is [8, 24, 4, 9, 2.2, 3.6] (docs/results/many_ovals/study.yaml).
    random_track: list[float] = field(default_factory=list)
    # Per learner; batch size and learning rate are learning.train.LEARNER_DEFAULTS'.
    epochs: dict[str, int] = field(default_factory=lambda: {
        n: d["epochs"] for n, d in LEARNER_DEFAULTS.items()})
    train_seed: int = 0
    laps: int = 17                 # Experiments 1 and 3.
    corrupted_trials: int = 10     # Experiment 2, per learner.
    ensemble_trials: int = 3       # Experiment 4,
    # on this schedule: a built-in scenario or a scenario YAML whose lap windows fault the
    # GPS, the left camera, and both cameras (Table I's blocks).
    ensemble_scenario: str = "paper"
    selector: str = "min_variance"
    experiments: list[int] = field(default_factory=lambda: [1, 2, 3, 4])


def load_study_config(path=None):
    config = StudyConfig()
    if path is None:
        return config
    try:
        return yaml_load_typed(filename=str(path), defaults=config)
    except YAML_ERRORS as e:
        raise ConfigError(f"{path}: {e}") from None


@dataclass
class Run:
    name: str
    experiment: int
    controller: str
    scenario: str
    laps: int
    seed: int = 0
    replay: bool = False


def planned_runs(study):
    """The drives of the experiments in ``study.experiments``, in the order they run."""
    runs = []
    if 1 in study.experiments:
        runs += [Run(f"alone_clean_{n}", 1, n, "clean", study.laps) for n in LEARNERS]
    if 2 in study.experiments:
        runs += [Run(f"alone_corrupted_{n}_{t}", 2, n, f"{n}_after_4",
                     CORRUPTION_LAPS + CRASH_WITHIN_LAPS, seed=t)
                 for n in LEARNERS for t in range(study.corrupted_trials)]
    if 3 in study.experiments:
        runs += [Run("expert_clean", 3, "expert", "clean", study.laps),
                 Run("ensemble_clean", 3, "ensemble", "clean", study.laps, replay=True)]
    if 4 in study.experiments:
        laps = load_scenario(study.ensemble_scenario).laps
        runs += [Run(f"ensemble_paper_{t}", 4, "ensemble", study.ensemble_scenario, laps,
                     seed=t, replay=t == 0) for t in range(study.ensemble_trials)]
    return runs


def evaluate(out, runs, models_dir, study):
    """The numbers and pass/fail checks of each experiment from the runs' summaries."""
    summaries = {r.name: read_json(out / "runs" / r.name / "summary.json") for r in runs}
    by_experiment = {e: [r for r in runs if r.experiment == e] for e in (1, 2, 3, 4)}
    results = {"study": dataclasses.asdict(study), "models_dir": shown(models_dir),
               "learners": _learner_metrics(Path(models_dir)), "experiments": {}}
    ex = results["experiments"]
    if by_experiment[1]:
        rows = {r.controller: _drive_row(summaries[r.name]) for r in by_experiment[1]}
        ex["1"] = {"rows": rows, "pass": all(not row["crashed"] and row["laps"] == study.laps
                                             for row in rows.values())}
    if by_experiment[2]:
        rows = {}
        for learner in LEARNERS:
            trials = [summaries[r.name] for r in by_experiment[2] if r.controller == learner]
            prompt = [s["crashed"] and CORRUPTION_LAPS <= s["laps_completed"]
                      < CORRUPTION_LAPS + CRASH_WITHIN_LAPS for s in trials]
            rows[learner] = {"trials": len(trials), "prompt_crashes": int(sum(prompt)),
                             "crashed_before_corruption": sum(
                                 s["crashed"] and s["laps_completed"] < CORRUPTION_LAPS
                                 for s in trials),
                             "crash_laps": [s["laps_completed"] + 1 if s["crashed"] else None
                                            for s in trials]}
        ex["2"] = {"rows": rows, "pass": all(
            row["prompt_crashes"] >= PROMPT_CRASH_FRACTION * row["trials"]
            for row in rows.values())}
    if by_experiment[3]:
        expert, ensemble = (_drive_row(summaries[n]) for n in ("expert_clean", "ensemble_clean"))
        lap_ratio = _ratio(ensemble["mean_lap_time_s"], expert["mean_lap_time_s"])
        rms_ratio = _ratio(ensemble["rms_lateral_error_m"], expert["rms_lateral_error_m"])
        ex["3"] = {"expert": expert, "ensemble": ensemble, "lap_time_ratio": lap_ratio,
                   "rms_lateral_ratio": rms_ratio,
                   "usage": summaries["ensemble_clean"]["usage"]["overall"],
                   "pass": (not ensemble["crashed"] and ensemble["laps"] == study.laps
                            and lap_time_close(lap_ratio) and lateral_close(rms_ratio))}
    if by_experiment[4]:
        trials = [summaries[r.name] for r in by_experiment[4]]
        table = usage_table(trials)
        laps = sum(s["laps_completed"] for s in trials)
        target = sum(s["laps_target"] for s in trials)
        drops = usage_drops(trials)
        ex["4"] = {"trials": [_drive_row(s) | {"switches": s["switches"]} for s in trials],
                   "laps_completed": laps, "laps_target": target, "table_i": table,
                   "usage_drops": drops,
                   "drops_shown": sum(d["verdict"] == "shown" for d in drops.values()),
                   "pass": laps == target and not any(s["crashed"] for s in trials)
                   and all(d["verdict"] != "reversed" for d in drops.values())}
    return results


def block_name(block):
    """A lap block's name in Table I, by the sensors faulted in it (all clean blocks alike)."""
    key = tuple(sorted(block["faulted"]))
    return BLOCK_NAMES.get(key, "+".join(key))


def usage_table(summaries):
    """{block name: {learner: percent}} over all trials, weighted by ticks, with the lap blocks
    grouped by the sensors faulted in them (all clean blocks together)."""
    ticks = {}
    for s in summaries:
        for block in s["usage"]["blocks"]:
            counts = ticks.setdefault(block_name(block), np.zeros(len(LEARNERS) + 1))
            shares = [block["usage"][n] or 0.0 for n in (*LEARNERS, "fail_safe")]
            counts += np.array(shares) / 100.0 * block["ticks"]
    return {name: {n: round(100 * float(c[i] / max(c.sum(), 1)), 1)
                   for i, n in enumerate((*LEARNERS, "fail_safe"))} for name, c in ticks.items()}


DROPS = [("GPS noise", "gps"), ("left-camera noise", "left"), ("both cameras", "left"),
         ("both cameras", "right")]  # The four bold comparisons of Table I.


def usage_drops(summaries, confidence=DROP_CONFIDENCE):
    """{"<learner> in <block>": {"faulted", "clean", "interval", "verdict"}} for the four bold
    comparisons of Table I over the lap blocks of ``summaries``' drives: a corrupted learner's
    mean share (%) in the blocks faulting its sensor (``faulted``) against the clean blocks'
    shares (``clean``) and their ``confidence`` prediction interval for that mean (Student's t
    over the clean blocks, taken as exchangeable). ``verdict``: "shown" below the interval,
    "reversed" above it, "within the clean spread" inside (or with fewer than two clean
    blocks): a learner that drives a few per cent of the clean ticks cannot show its drop in
    one drive's four clean blocks, and a point comparison would read noise as a verdict."""
    shares = {}
    for s in summaries:
        for block in s["usage"]["blocks"]:
            shares.setdefault(block_name(block), []).append(block["usage"])
    clean, out = shares.get("clean", []), {}
    for name, learner in DROPS:
        if name not in shares:
            continue
        faulted = [u[learner] or 0.0 for u in shares[name]]
        base = np.array([u[learner] or 0.0 for u in clean])
        mean, interval, verdict = float(np.mean(faulted)), None, "within the clean spread"
        if len(base) >= 2:
            half = (stats.t.ppf(0.5 + confidence / 2, len(base) - 1) * base.std(ddof=1)
                    * np.sqrt(1 / len(faulted) + 1 / len(base)))
            interval = [round(float(base.mean() - half), 2), round(float(base.mean() + half), 2)]
            verdict = ("shown" if mean < interval[0] else "reversed" if mean > interval[1]
                       else verdict)
        out[f"{learner} in {name}"] = {"faulted": round(mean, 2), "clean": base.round(2).tolist(),
                                      "interval": interval, "verdict": verdict}
    return out


def lap_time_close(ratio):
    """Experiment 3's lap-time check on the ensemble / expert ratio (None: no lap)."""
    return ratio is not None and abs(ratio - 1) <= LAP_TIME_TOLERANCE


def lateral_close(ratio):
    """Experiment 3's lateral-error check on the ensemble / expert ratio."""
    return ratio is not None and ratio <= RMS_LATERAL_RATIO_MAX


def _ratio(a, b):
    return a / b if a is not None and b else None  # E.g. a crash before the first lap.


def _drive_row(summary):
    return {"laps": summary["laps_completed"], "crashed": summary["crashed"],
            "mean_lap_time_s": mean_lap_time_s(summary),
            "rms_lateral_error_m": summary["rms_lateral_error_m"],
            "mean_speed_mps": summary["mean_speed_mps"],
            "realtime_factor": summary["realtime_factor"]}


def _learner_metrics(models_dir):
    rows = {}
    for learner in LEARNERS:
        m = read_json(models_dir / learner / "metrics.json")
        if m:
            rows[learner] = {"val_rmse_steer": m["val_rmse"]["steer"],
                             "variance_ratio": m["variance_ratio"]["ratio"],
                             "epochs": m["epochs"], "train_seconds": m["train_seconds"]}
    return rows


