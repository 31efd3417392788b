"""The study's ``report.md`` (and ``usage.png``) from the results dict of study.evaluate."""

import platform
from pathlib import Path

from ebnn_drake.bench import machine
from ebnn_drake.config import LEARNERS
from ebnn_drake.plots import plot_usage
from ebnn_drake.study import (
    BLOCK_NAMES,
    CORRUPTION_LAPS,
    CRASH_WITHIN_LAPS,
    DROP_CONFIDENCE,
    LAP_TIME_TOLERANCE,
    PAPER_TABLE_I,
    PROMPT_CRASH_FRACTION,
    RMS_LATERAL_RATIO_MAX,
    StudyConfig,
    lap_time_close,
    lateral_close,
    planned_runs,
)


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
        add(f"## Experiment 2: each learner alone, its sensor corrupted after {CORRUPTION_LAPS} "
            f"laps — pass: {_yes(ex['2']['pass'])}\n")
        add(f"A pass is a crash within {CRASH_WITHIN_LAPS} laps of the corruption in ≥ "
            f"{PROMPT_CRASH_FRACTION:.0%} of trials.\n")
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
        add(f"Ensemble / expert: lap time {_fmt(lap, 3)} (within {LAP_TIME_TOLERANCE:.0%}: "
            f"{_yes(lap_time_close(lap))}), RMS lateral error {_fmt(rms)} "
            f"(≤ {RMS_LATERAL_RATIO_MAX:g}: {_yes(lateral_close(rms))}). "
            "Usage: " + ", ".join(f"{n} {v}%" for n, v in e3["usage"].items() if v) + ".\n")
        add("![ensemble clean](runs/ensemble_clean/trajectory.png)\n")
    if "4" in ex:
        e4 = ex["4"]
        schedule = Path(results["study"].get("ensemble_scenario", "paper")).stem
        add(f"## Experiment 4: the ensemble on the {'17-lap' if schedule == 'paper' else schedule} "
            f"schedule — pass: {_yes(e4['pass'])}\n")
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
        add(f"\nA corrupted learner's share (%) in its faulted blocks against the clean blocks' "
            f"shares and their {DROP_CONFIDENCE:.0%} prediction interval; the drops shown by "
            f"these drives: {e4['drops_shown']} of {len(e4['usage_drops'])} (a pass needs none "
            "reversed; a learner that drives a few per cent of the clean ticks cannot show its "
            "drop in one drive: `ebnn-drake campaign --spec paper` judges them over 3 training "
            "× 5 drive seeds with intervals).\n")
        add("| drop | faulted | clean blocks | interval | verdict |")
        add("|---|---|---|---|---|")
        for k, d in e4["usage_drops"].items():
            interval = "–" if d["interval"] is None else "[{}, {}]".format(*d["interval"])
            add(f"| {k} | {d['faulted']:.1f} | {', '.join(f'{c:.1f}' for c in d['clean'])} | "
                f"{interval} | {d['verdict']} |")
        add("")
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
