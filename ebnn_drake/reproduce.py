"""The whole study of the paper from nothing: collect → train → the four experiments → report.

``reproduce()`` is ``ebnn-drake reproduce``; ``ebnn-drake demo`` runs its last experiment only,
with the shipped weights. Every stage writes into its own directory under ``out_dir`` and is
skipped when its results are already there, so an interrupted study resumes where it stopped
(collection and training resume inside a stage too).

The experiments (paper §V, DESIGN §7), each one ``drive()`` into ``out_dir/runs/<name>``:

1. ``alone_clean_<learner>``: each learner alone, clean, ``laps`` laps.
2. ``alone_corrupted_<learner>_<trial>``: each learner alone, its sensor corrupted after 4 clean
   laps (the ``<sensor>_after_4`` scenarios), ``corrupted_trials`` seeds, to lap 6: a pass is a
   crash within 2 laps of the corruption.
3. ``ensemble_clean`` beside ``expert_clean``: lap time and lateral error against the expert's.
4. ``ensemble_paper_<trial>``: the 17-lap paper schedule, ``ensemble_trials`` seeds; Table I.
"""

import dataclasses
import platform
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_load_typed
from tqdm import tqdm

from ebnn_drake.bench import machine
from ebnn_drake.config import LEARNERS, YAML_ERRORS, Config, ConfigError
from ebnn_drake.faults import load_scenario
from ebnn_drake.files import read_json, write_json
from ebnn_drake.learning.train import LEARNER_DEFAULTS
from ebnn_drake.plots import plot_usage

# Paper Table I (usage %, GPS / left / right) by the sensors faulted in the lap block.
PAPER_TABLE_I = {(): (73.4, 13.9, 12.7), ("gps",): (22.7, 42.7, 34.6),
                 ("left",): (72.5, 10.0, 17.5), ("left", "right"): (83.6, 8.1, 8.3)}
BLOCK_NAMES = {(): "clean", ("gps",): "GPS noise", ("left",): "left-camera noise",
               ("left", "right"): "both cameras"}
CORRUPTION_LAPS = 4   # The *_after_4 scenarios.
CRASH_WITHIN_LAPS = 2


@dataclass
class StudyConfig:
    """What ``reproduce`` runs; load overrides from YAML with :func:`load_study_config`."""

    profile: str = "cpu"
    collect_laps: int = 100
    recovery_std: float = 0.15
    random_start: bool = True      # See collect.collect.
    # Per learner; batch size and learning rate are learning.train.LEARNER_DEFAULTS'.
    epochs: dict[str, int] = field(default_factory=lambda: {
        n: d["epochs"] for n, d in LEARNER_DEFAULTS.items()})
    train_seed: int = 0
    laps: int = 17                 # Experiments 1 and 3.
    corrupted_trials: int = 10     # Experiment 2, per learner.
    ensemble_trials: int = 3       # Experiment 4.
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
        runs += [Run(f"ensemble_paper_{t}", 4, "ensemble", "paper", load_scenario("paper").laps,
                     seed=t, replay=t == 0) for t in range(study.ensemble_trials)]
    return runs


def reproduce(out_dir, study=None, config=None, models_dir=None, progress=True):
    """Runs (or resumes) the study into ``out_dir``; returns the results dict also written to
    ``results.json`` beside ``report.md``. With ``models_dir`` the collect and train stages are
    skipped and those learners drive."""
    from ebnn_drake.collect import collect
    from ebnn_drake.learning.train import train
    from ebnn_drake.run import drive
    from ebnn_drake.systems.min_variance_selector import SelectorConfig

    study = study or StudyConfig()
    config = config or Config()
    try:
        selector = SelectorConfig(strategy=study.selector).validate()
    except ValueError as e:
        raise ConfigError(f"study selector: {e}") from None
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    timings = read_json(out / "timings.json") or {}
    if models_dir is None:
        models_dir = out / "models"
        started = time.perf_counter()
        collect(config, study.collect_laps, out / "data", recovery_std=study.recovery_std,
                progress=progress, random_start=study.random_start)
        timings.setdefault("collect_s", time.perf_counter() - started)
        for learner in LEARNERS:
            started = time.perf_counter()
            metrics_path = models_dir / learner / "metrics.json"
            done = (read_json(metrics_path) or {}).get("epochs") == study.epochs[learner]
            if not done:
                options = LEARNER_DEFAULTS[learner] | {"epochs": study.epochs[learner]}
                train(out / "data", learner, study.profile, models_dir / learner,
                      seed=study.train_seed, progress=progress, **options)
                timings[f"train_{learner}_s"] = time.perf_counter() - started
            write_json(out / "timings.json", timings)
    runs = planned_runs(study)
    for run in tqdm(runs, desc="experiments", unit="run", disable=not progress):
        run_dir = out / "runs" / run.name
        if (run_dir / "summary.json").exists():
            continue
        started = time.perf_counter()
        drive(dataclasses.replace(config, seed=config.seed + run.seed), run.controller,
              run.laps, run.scenario, run_dir, models_dir=models_dir, selector_config=selector,
              progress=progress, replay=run.replay)
        timings[f"run_{run.name}_s"] = time.perf_counter() - started
        write_json(out / "timings.json", timings)
    results = evaluate(out, runs, models_dir, study)
    results["timings_s"] = timings
    write_json(out / "results.json", results)
    write_report(out, results)
    return results


def evaluate(out, runs, models_dir, study):
    """The numbers and pass/fail checks of each experiment from the runs' summaries."""
    summaries = {r.name: read_json(out / "runs" / r.name / "summary.json") for r in runs}
    by_experiment = {e: [r for r in runs if r.experiment == e] for e in (1, 2, 3, 4)}
    results = {"study": dataclasses.asdict(study), "models_dir": str(models_dir),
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
            prompt = [s["crashed"] and s["laps_completed"] < CORRUPTION_LAPS + CRASH_WITHIN_LAPS
                      and s["laps_completed"] >= CORRUPTION_LAPS for s in trials]
            rows[learner] = {"trials": len(trials), "prompt_crashes": int(sum(prompt)),
                             "crashed_before_corruption": sum(
                                 s["crashed"] and s["laps_completed"] < CORRUPTION_LAPS
                                 for s in trials),
                             "crash_laps": [s["laps_completed"] + 1 if s["crashed"] else None
                                            for s in trials]}
        ex["2"] = {"rows": rows, "pass": all(row["prompt_crashes"] >= 0.9 * row["trials"]
                                             for row in rows.values())}
    if by_experiment[3]:
        expert, ensemble = (_drive_row(summaries[n]) for n in ("expert_clean", "ensemble_clean"))
        lap_ratio = _ratio(ensemble["mean_lap_time_s"], expert["mean_lap_time_s"])
        rms_ratio = _ratio(ensemble["rms_lateral_error_m"], expert["rms_lateral_error_m"])
        ex["3"] = {"expert": expert, "ensemble": ensemble, "lap_time_ratio": lap_ratio,
                   "rms_lateral_ratio": rms_ratio,
                   "usage": summaries["ensemble_clean"]["usage"]["overall"],
                   "pass": (not ensemble["crashed"] and ensemble["laps"] == study.laps
                            and lap_ratio is not None and abs(lap_ratio - 1) <= 0.10
                            and rms_ratio <= 2.0)}
    if by_experiment[4]:
        trials = [summaries[r.name] for r in by_experiment[4]]
        table = usage_table(trials)
        laps = sum(s["laps_completed"] for s in trials)
        target = sum(s["laps_target"] for s in trials)
        checks = usage_drops(table)
        ex["4"] = {"trials": [_drive_row(s) | {"switches": s["switches"]} for s in trials],
                   "laps_completed": laps, "laps_target": target, "table_i": table,
                   "usage_drops": checks,
                   "pass": laps == target and not any(s["crashed"] for s in trials)
                   and all(checks.values())}
    return results


def usage_table(summaries):
    """{block name: {learner: percent}} over all trials, weighted by ticks, with the lap blocks
    grouped by the sensors faulted in them (all clean blocks together)."""
    ticks = {}
    for s in summaries:
        for block in s["usage"]["blocks"]:
            key = tuple(sorted(block["faulted"]))
            counts = ticks.setdefault(key, np.zeros(len(LEARNERS) + 1))
            shares = [block["usage"][n] or 0.0 for n in (*LEARNERS, "fail_safe")]
            counts += np.array(shares) / 100.0 * block["ticks"]
    return {BLOCK_NAMES.get(k, "+".join(k)): {
        n: round(100 * float(c[i] / max(c.sum(), 1)), 1)
        for i, n in enumerate((*LEARNERS, "fail_safe"))} for k, c in ticks.items()}


def usage_drops(table):
    """The four bold comparisons of Table I: a corrupted learner is used less than when clean."""
    clean = table.get("clean", {})
    pairs = [("GPS noise", "gps"), ("left-camera noise", "left"), ("both cameras", "left"),
             ("both cameras", "right")]
    return {f"{learner} in {block}": table[block][learner] < clean[learner]
            for block, learner in pairs if block in table and clean}


def _ratio(a, b):
    return a / b if a is not None and b else None  # E.g. a crash before the first lap.


def _drive_row(summary):
    lap_times = summary["lap_times_s"]
    return {"laps": summary["laps_completed"], "crashed": summary["crashed"],
            "mean_lap_time_s": float(np.mean(lap_times)) if lap_times else None,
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


def _fmt(value, digits=2):
    return "–" if value is None else f"{value:.{digits}f}"


def _yes(flag):
    return "**yes**" if flag else "**no**"


def write_report(out, results):
    """``report.md`` (and ``usage.png``) from the results dict."""
    ex, lines = results["experiments"], []
    add = lines.append
    add("# ebnn_drake: reproduction of Lee et al. 2019\n")
    add(f"Profile `{results['study']['profile']}`, selector `{results['study']['selector']}`, "
        f"learners from `{results['models_dir']}`. Machine: {machine()}, Python "
        f"{platform.python_version()}. "
        "All numbers below are recomputed from the runs under `runs/` by `ebnn-drake "
        "reproduce` (`results.json` has them all).\n")
    if results["learners"]:
        add("## Learners\n")
        add("| learner | epochs | val RMSE steer | variance ratio (fault / clean) | train s |")
        add("|---|---|---|---|---|")
        for n, m in results["learners"].items():
            add(f"| {n} | {m['epochs']} | {m['val_rmse_steer']:.3f} | "
                f"{m['variance_ratio']:.1f} | {m['train_seconds']:.0f} |")
        add("")
    if "1" in ex:
        add(f"## Experiment 1: each learner alone, clean — pass: {_yes(ex['1']['pass'])}\n")
        _drive_table(add, ex["1"]["rows"])
    if "2" in ex:
        add("## Experiment 2: each learner alone, its sensor corrupted after 4 laps — pass: "
            f"{_yes(ex['2']['pass'])}\n")
        add(f"A pass is a crash within {CRASH_WITHIN_LAPS} laps of the corruption in ≥ 90% "
            "of trials.\n")
        add("| learner | prompt crashes | crashed before the fault | crash lap per trial |")
        add("|---|---|---|---|")
        for n, r in ex["2"]["rows"].items():
            add(f"| {n} | {r['prompt_crashes']}/{r['trials']} | "
                f"{r['crashed_before_corruption']} | {r['crash_laps']} |")
        add("")
    if "3" in ex:
        e3 = ex["3"]
        add(f"## Experiment 3: the ensemble, clean, against the expert — pass: "
            f"{_yes(e3['pass'])}\n")
        _drive_table(add, {"expert": e3["expert"], "ensemble": e3["ensemble"]})
        lap, rms = e3["lap_time_ratio"], e3["rms_lateral_ratio"]
        add(f"Ensemble / expert: lap time {_fmt(lap, 3)} (within 10%: "
            f"{_yes(lap is not None and abs(lap - 1) <= 0.1)}), RMS lateral error "
            f"{_fmt(rms)} (≤ 2: {_yes(rms is not None and rms <= 2)}). "
            "Usage: " + ", ".join(f"{n} {v}%" for n, v in e3["usage"].items() if v) + ".\n")
        add("![ensemble clean](runs/ensemble_clean/trajectory.png)\n")
    if "4" in ex:
        e4 = ex["4"]
        add(f"## Experiment 4: the ensemble on the 17-lap schedule — pass: {_yes(e4['pass'])}\n")
        add(f"{e4['laps_completed']} of {e4['laps_target']} laps completed over "
            f"{len(e4['trials'])} trial(s); crashes: "
            f"{sum(t['crashed'] for t in e4['trials'])}.\n")
        add("Table I, learner usage (% of ticks), ours beside the paper's:\n")
        add("| lap block | GPS ours / paper | left ours / paper | right ours / paper | "
            "fail-safe |")
        add("|---|---|---|---|---|")
        for key, name in BLOCK_NAMES.items():
            ours = e4["table_i"].get(name)
            if ours:
                paper = PAPER_TABLE_I[key]
                cells = [f"{ours[n]:.1f} / {p}" for n, p in zip(LEARNERS, paper)]
                add(f"| {name} | " + " | ".join(cells) + f" | {ours['fail_safe']:.1f} |")
        add("\nCorrupted learner used less than in the clean blocks: " + ", ".join(
            f"{k} {_yes(v)}" for k, v in e4["usage_drops"].items()) + ".\n")
        _drive_table(add, {f"trial {i}": t for i, t in enumerate(e4["trials"])})
        plot_usage(out / "usage.png", e4["table_i"], PAPER_TABLE_I, BLOCK_NAMES, LEARNERS)
        add("![usage](usage.png)\n")
        add("![trajectory by learner](runs/ensemble_paper_0/trajectory.png)\n")
        add("![variances](runs/ensemble_paper_0/variance.png)\n")
        add("Replay (Meshcat, open in a browser; the trail is coloured by the learner driving): "
            "[runs/ensemble_paper_0/replay.html](runs/ensemble_paper_0/replay.html)\n")
    if results.get("timings_s"):
        add("## Wall time (s)\n")
        stages = stage_times(results["timings_s"], StudyConfig(**results["study"]))
        add(", ".join(f"{k} {v:.0f}" for k, v in stages.items()) + "\n")
    (out / "report.md").write_text("\n".join(lines))


def stage_times(timings, study):
    """{stage: seconds} from timings.json: collect, train per learner, and each experiment's
    drives summed."""
    experiment_of = {r.name: r.experiment for r in planned_runs(study)}
    stages = {}
    for key, seconds in timings.items():
        name = key.removesuffix("_s")
        if name.startswith("run_"):
            run = name.removeprefix("run_")
            name = f"experiment {experiment_of[run]}" if run in experiment_of else run
        stages[name] = stages.get(name, 0.0) + seconds
    return stages


def _drive_table(add, rows):
    add("| controller | laps | crashed | mean lap time s | RMS lateral m | mean V_x m/s | "
        "realtime factor |")
    add("|---|---|---|---|---|---|---|")
    for name, r in rows.items():
        add(f"| {name} | {r['laps']} | {r['crashed']} | {_fmt(r['mean_lap_time_s'])} | "
            f"{_fmt(r['rms_lateral_error_m'], 3)} | {_fmt(r['mean_speed_mps'])} | "
            f"{_fmt(r['realtime_factor'])} |")
    add("")
