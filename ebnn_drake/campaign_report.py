"""A campaign's numbers (``campaign.json``) and report (``campaign.md`` with its figures).

Every number is recomputed from the drives' ``result.json`` and ``log.npz`` and the learners'
``metrics.json``, with a 95% (``CampaignSpec.confidence``) cluster-bootstrap interval over
learner sets and the drives within them (campaign_metrics).
"""

import dataclasses
import importlib.metadata
import platform
from pathlib import Path

import numpy as np

from ebnn_drake.bench import machine
from ebnn_drake.campaign import ran_with
from ebnn_drake.campaign_metrics import (
    OPTIONAL_SCORES,
    RECOVERY_S,
    SCORES,
    SELECTOR,
    bootstrap_weights,
    detection_ticks,
    estimate,
    pooled_auroc,
    pooled_ratio,
    pooled_roc,
    weighted_mean,
    weighted_median,
)
from ebnn_drake.config import LEARNERS, TICK_S, TrackConfig
from ebnn_drake.faults import FaultWindow, Scenario, fault_name
from ebnn_drake.files import read_json, write_json
from ebnn_drake.plots import plot_roc, plot_table_i, plot_trajectory_blocks
from ebnn_drake.study import BLOCK_NAMES, DROPS, PAPER_TABLE_I
from ebnn_drake.survival_criteria import MIN_AUROC, survival_criteria
from ebnn_drake.track import OvalTrack

SWITCHES_PER_MINUTE = 60.0 / TICK_S  # Switches per tick -> per minute.


def write_campaign(out, spec, plan, errors, wall_s):
    """Writes campaign.json and campaign.md (and the figures) into ``out``; returns the dict."""
    out = Path(out)
    history = read_json(out / "invocations.json") or []  # campaign.run_campaign writes it.
    conditions = condition_metrics(out, spec, plan)
    done = sum(1 for c in conditions for _ in c["done"])
    campaign = {
        "spec": dataclasses.asdict(spec), "machine": machine(),
        "python": platform.python_version(), "packages": package_versions(),
        "wall_time_s": {"this_run": round(wall_s, 1),
                        "all_runs": round(sum(h["wall_time_s"] for h in history), 1)},
        "tasks": {"total": len(plan.tasks), "drives_done": done, "failed": len(errors)},
        "errors": list(errors.values()),
        "learner_sets": {name: _learner_metrics(learners) for name, learners in plan.sets.items()},
        "conditions": [{k: v for k, v in c.items() if k != "done"} for c in conditions],
        **_survival_by_variant(conditions)}
    write_json(out / "campaign.json", campaign)
    _write_markdown(out, campaign, conditions)
    return campaign


# What a seeded drive's float rounding depends on, besides the machine (pyproject.toml).
NUMERIC_PACKAGES = ("drake", "torch", "onnxruntime", "numpy", "numba", "llvmlite", "scipy",
                    "scikit-learn", "opencv-python-headless")


def condition_metrics(out, spec, plan):
    """The metrics of each of ``plan``'s conditions from the drives finished under ``out``,
    each with its drives' results in ``done``."""
    return [_condition(Path(out), c, spec, plan.tasks) for c in plan.conditions]


def package_versions():
    """{package: installed version} of NUMERIC_PACKAGES."""
    return {name: importlib.metadata.version(name) for name in NUMERIC_PACKAGES}


def _survival_by_variant(conditions):
    """{"survival_criteria": the criteria over the conditions of the spec's own variant,
    "survival_criteria_by_variant": {variant: its criteria} for the others that have any}."""
    by_variant = {v: survival_criteria([c for c in conditions if c["variant"] == v])
                  for v in dict.fromkeys(c["variant"] for c in conditions)}
    own = by_variant.pop("", None)
    return {"survival_criteria": own,
            "survival_criteria_by_variant": {v: c for v, c in by_variant.items() if c}}


def _learner_metrics(learners):
    rows = {}
    for learner, directory in learners.items():
        m = read_json(Path(directory) / "metrics.json")
        if m:
            rows[learner] = {"dir": str(directory), "val_rmse_steer": m["val_rmse"]["steer"],
                             "variance_ratio": m["variance_ratio"]["ratio"],
                             "epochs": m["epochs"], "seed": m["train_config"]["seed"]}
    return rows


def _condition(out, condition, spec, tasks):
    """The metrics of one condition, pooled over its finished drives."""
    results = [(key, r) for key in condition["drives"]
               if (r := read_json(out / key / "result.json"))]
    sets = list(dict.fromkeys(r["set"] for _, r in results))
    results.sort(key=lambda kr: sets.index(kr[1]["set"]))  # Drives numbered set after set.
    row = {k: condition[k] for k in ("grid", "variant", "group", "controller", "scenario",
                                     "selector")}
    row.update(planned=len(condition["drives"]), drives=len(results), learner_sets=sets,
               done=dict(results),  # key -> result.json
               # Drives whose selector or config differ from this plan's (run before a
               # default changed), and drives that did not record theirs.
               ran_otherwise=sum(r["ran_with"] != ran_with(tasks[key].args)
                                 for key, r in results if "ran_with" in r),
               ran_with_unrecorded=sum("ran_with" not in r for _, r in results))
    if not results:
        return row
    weights = bootstrap_weights([sum(r["set"] == s for _, r in results) for s in sets],
                                spec.bootstrap_resamples)

    def ci(statistic):
        return estimate(statistic, weights, spec.confidence)

    drives = [r for _, r in results]
    column = lambda name: [np.nan if d[name] is None else float(d[name]) for d in drives]
    row.update(
        crashes=int(sum(d["crashed"] for d in drives)),
        crash_rate=ci(weighted_mean(column("crashed"))),
        laps_completed=ci(weighted_mean(column("laps_completed"))),
        laps_target=drives[0]["laps_target"],
        crash_laps=sorted(d["laps_completed"] + 1 for d in drives if d["crashed"]),
        rms_lateral_error_m=ci(weighted_mean(column("rms_lateral_error_m"))),
        mean_lap_time_s=ci(weighted_mean(column("mean_lap_time_s"))),
        realtime_factor=ci(weighted_mean(column("realtime_factor"))))
    ticks = [detection_ticks(dict(np.load(out / key / "log.npz")), r["rank_by"])
             for key, r in results]
    row["detection"] = _detection(drives, ticks, ci)
    if "fail_safe_ticks" in drives[0]:  # The ensemble's.
        row["false_switches_per_min"] = ci(pooled_ratio(
            column("clean_switches"), column("clean_ticks"), SWITCHES_PER_MINUTE))
        row["fail_safe_pct"] = ci(pooled_ratio(column("fail_safe_ticks"), column("ticks"), 100))
        row["grip_braked_pct"] = ci(pooled_ratio(
            [d.get("grip_braked_ticks", 0) for d in drives], column("ticks"), 100))
        stops = [d["stop_after_onset_s"] for d in drives if d.get("stopped_safely")]
        row["stopped_safely"] = len(stops)
        # A stop in a drive without a fault (the departure monitor's) has no onset.
        row["stop_after_onset_s_max"] = max((s for s in stops if s is not None), default=None)
        widest = [d.get("fail_safe_max_abs_lateral_m") for d in drives]
        row["fail_safe_max_abs_lateral_m"] = max((w for w in widest if w is not None),
                                                 default=None)
    if "table_i" in drives[0]:
        blocks = list(dict.fromkeys(b for d in drives for b in d["table_i"]))
        row["table_i"] = {b: {n: ci(weighted_mean([d["table_i"].get(b, {}).get(n, np.nan)
                                                   for d in drives]))
                              for n in (*LEARNERS, "fail_safe")} for b in blocks}
        row["table_i_drops"] = table_i_drops(drives, ci)
    return row


def table_i_drops(drives, ci):
    """{"<learner> in <block>": ci of the mean drop, with its "verdict"} for Table I's drops
    paired within each drive (its faulted block's share less its clean blocks', percentage
    points), so that the spread between learner sets does not hide them: "shown" where the
    whole interval is below 0, "reversed" above, else "not shown"."""
    out = {}
    for block, learner in DROPS:
        if not any(block in d["table_i"] for d in drives):
            continue
        e = ci(weighted_mean([d["table_i"][block][learner] - d["table_i"]["clean"][learner]
                              if block in d["table_i"] and "clean" in d["table_i"] else np.nan
                              for d in drives]))
        e["verdict"] = ("–" if e["mean"] is None else "shown" if e["high"] < 0
                        else "reversed" if e["low"] > 0 else "not shown")
        out[f"{learner} in {block}"] = e
    return out


def _detection(drives, ticks, ci):
    """[{learner, fault, auroc per score, latency, time on corrupted}] for each learner and
    each fault type present on its own sensor in these drives."""
    rows = []
    pairs = sorted({(learner, code) for t in ticks for learner, e in t.items()
                    for code in np.unique(e["fault"]) if code > 0})
    for learner, code in pairs:
        fault = fault_name(learner, code)
        kept = [(i, t[learner]) for i, t in enumerate(ticks) if learner in t]
        fault_of = np.concatenate([e["fault"] for _, e in kept])
        mask = (fault_of == code) | (fault_of == 0)
        drive_of = np.concatenate([np.full(len(e["fault"]), i) for i, e in kept])[mask]
        labels = fault_of[mask] == code
        row = {"learner": learner, "fault": fault, "positive_ticks": int(labels.sum()),
               "negative_ticks": int((~labels).sum()), "auroc": {}, "roc": {}}
        for score in [s for s in (*SCORES, *OPTIONAL_SCORES) if all(s in e for _, e in kept)]:
            scores = np.concatenate([e[score] for _, e in kept])[mask]
            row["auroc"][score] = ci(pooled_auroc(labels, scores, drive_of))
            fpr, tpr = pooled_roc(labels, scores)
            keep = np.unique(np.linspace(0, len(fpr) - 1, min(len(fpr), 200)).astype(int))
            row["roc"][score] = {"fpr": fpr[keep].round(5).tolist(),
                                 "tpr": tpr[keep].round(5).tolist()}
        if all(SELECTOR in e for _, e in kept):
            row["selector_errors"] = _selector_errors(kept, mask, labels, drive_of,
                                                      len(ticks), ci)
        if "windows" in drives[0]:
            windows = [(i, w) for i, d in enumerate(drives) for w in d["windows"]
                       if w["learner"] == learner and w["fault"] == fault]
            driving = [(i, w) for i, w in windows if w["driving_at_onset"]]
            row["windows"] = len(windows)
            row["windows_driving_at_onset"] = len(driving)
            row["latency_ticks"] = ci(weighted_median(
                [np.inf if w["latency_ticks"] is None else w["latency_ticks"]
                 for _, w in driving], [i for i, _ in driving])) if driving else None
            cells = [d["corrupted"].get(learner, {}).get(fault, {"driven": 0, "faulted": 0})
                     for d in drives]
            row["time_on_corrupted_pct"] = ci(pooled_ratio(
                [c["driven"] for c in cells], [c["faulted"] for c in cells], 100.0))
        rows.append(row)
    return rows


def _selector_errors(kept, mask, labels, drive_of, drives, ci):
    """Where the score the selector acts on errs, in % of the positive (material) or negative
    (clean) ticks: faulted ticks on which the learner was trusted (missed), and clean ticks on
    which it was passed over (false alarms), those with the car standing and those within
    RECOVERY_S after a fault window on the sensor."""
    column = lambda name: np.concatenate([e[name] for _, e in kept])[mask]
    passed = column(SELECTOR) == np.finfo(float).max
    count = lambda ticks: np.bincount(drive_of, weights=ticks, minlength=drives)
    positives, negatives = count(labels), count(~labels)
    false_alarms = ~labels & passed
    return {"missed_pct": ci(pooled_ratio(count(labels & ~passed), positives, 100.0)),
            "false_alarm_pct": ci(pooled_ratio(count(false_alarms), negatives, 100.0)),
            "false_alarm_standing_pct": ci(pooled_ratio(
                count(false_alarms & column("standing")), negatives, 100.0)),
            "false_alarm_after_window_pct": ci(pooled_ratio(
                count(false_alarms & column("after_window")), negatives, 100.0))}


# --- campaign.md ------------------------------------------------------------------------------

def _stops(condition):
    if "stopped_safely" not in condition:
        return "–"
    slowest = condition["stop_after_onset_s_max"]
    widest = condition.get("fail_safe_max_abs_lateral_m")
    return (f"{condition['stopped_safely']}" + ("" if slowest is None else f" ({slowest:.2f})")
            + ("" if widest is None else f", {widest:.2f} m"))


def _ci(e, digits=2, scale=1.0):
    if not e or e["mean"] is None:
        return "–"
    value = lambda x: "∞" if not np.isfinite(x) else f"{scale * x:.{digits}f}"
    return f"{value(e['mean'])} [{value(e['low'])}, {value(e['high'])}]"


def _write_markdown(out, campaign, conditions):
    spec, lines = campaign["spec"], []
    add = lines.append
    pct = round(100 * spec["confidence"])
    add(f"# Campaign `{spec['name']}`\n")
    add(f"Machine: {campaign['machine']}, Python {campaign['python']}"
        + "".join(f", {name} {v}" for name, v in campaign.get("packages", {}).items())
        + ". Wall time "
        f"{campaign['wall_time_s']['all_runs'] / 60:.1f} min over all invocations "
        f"({campaign['wall_time_s']['this_run'] / 60:.1f} min in the last). Tasks: "
        f"{campaign['tasks']['total']}, failed: {campaign['tasks']['failed']}. Intervals: "
        f"{pct}% two-stage cluster bootstrap (learner sets, then drives within them; "
        f"{spec['bootstrap_resamples']} resamples). Every number is in `campaign.json`.\n")
    if campaign["errors"]:
        add("## Failed tasks\n")
        for e in campaign["errors"]:
            add(f"- `{e['task']}`: {e['error']}")
        add("")
    add("## Learner sets\n")
    add("| set | learner | seed | epochs | val RMSE steer | variance ratio (fault / clean) |")
    add("|---|---|---|---|---|---|")
    for name, rows in campaign["learner_sets"].items():
        for learner, m in rows.items():
            add(f"| {name} | {learner} | {m['seed']} | {m['epochs']} | "
                f"{m['val_rmse_steer']:.3f} | {m['variance_ratio']:.1f} |")
    add("\n## Drives\n")
    add("| grid | learner sets | controller | scenario | selector | drives | crashes | crash rate "
        "| laps completed | RMS lateral m | false switches / min | fail-safe % | stopped "
        "(slowest, s after the first fault; widest, m off the line in the fail-safe) |")
    add("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for c in conditions:
        if not c["drives"]:
            add(f"| {c['grid']} | {c['group']} | {c['controller']} | {c['scenario']} | "
                f"{c['selector']} | 0/{c['planned']} | | | | | | | |")
            continue
        add(f"| {c['grid']} | {c['group']} | {c['controller']} | {c['scenario']} | "
            f"{c['selector']} | {c['drives']}/{c['planned']} | {c['crashes']} | {_ci(c['crash_rate'])} | "
            f"{_ci(c['laps_completed'], 1)} of {c['laps_target']} | "
            f"{_ci(c['rms_lateral_error_m'], 3)} | {_ci(c.get('false_switches_per_min'), 1)} | "
            f"{_ci(c.get('fail_safe_pct'), 1)} | {_stops(c)} |")
    add("\nCrash laps (alone drives, lap in which the car left the track): " + "; ".join(
        f"{c['group']} {c['controller']} on {c['scenario']}: {c['crash_laps']}"
        for c in conditions
        if c["drives"] and c["controller"] != "ensemble" and c["crash_laps"]) + "\n")
    otherwise = sum(c["ran_otherwise"] for c in conditions)
    unrecorded = sum(c["ran_with_unrecorded"] for c in conditions)
    if otherwise or unrecorded:
        add(f"**{otherwise} drives ran with a selector or config other than this plan's** "
            f"(their result.json's `ran_with`: a default changed after they ran), and "
            f"{unrecorded} did not record theirs (run before result.json recorded it).\n")
    add("## Fault detection\n")
    add("AUROC of each learner's score (the selector's ranking variance, and its epistemic and "
        "aleatoric parts) as a detector of its own sensor's fault on a tick (positives: the "
        "fault present and material, i.e. changing the reading beyond "
        "campaign_metrics.MATERIAL_DEVIATION; negatives: no fault on that sensor; faulted "
        "ticks that are not material are left out). Latency: ticks from a window's first "
        "material tick until the selector stops using the faulted learner, over the windows "
        "it was driving then (∞: it drove to the window's end). Time on corrupted: % of the "
        "learner's material faulted ticks on which it drove. AUROC density: of the learner's "
        "feature density (learning/density.py), where it was logged. AUROC monitor: of the "
        "sensor monitor's suspect flag, for drives with monitors (a separate component, not "
        "the learner's own uncertainty). AUROC selector: of the score the ensemble's selector "
        "acts on, the variance where it trusted the learner and the largest value where it "
        "passed it over (density gate, monitor, cross-check, fail-safe threshold). AUROC "
        "cross-check: of the LearnerCrossCheck's disagreement, for drives with it.\n")
    add("| grid | learner sets | controller | scenario | selector | learner | fault "
        "| AUROC variance | AUROC epistemic | AUROC aleatoric | AUROC density | AUROC monitor "
        "| AUROC selector | AUROC cross-check | latency ticks (median) | windows driving / all "
        "| time on corrupted % |")
    add("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for c in conditions:
        for d in c.get("detection", []):
            windows = (f"{d['windows_driving_at_onset']}/{d['windows']}" if "windows" in d
                       else "–")
            add(f"| {c['grid']} | {c['group']} | {c['controller']} | {c['scenario']} | "
                f"{c['selector']} | {d['learner']} | {d['fault']} | "
                + " | ".join(_ci(d["auroc"].get(s), 3) for s in (*SCORES, *OPTIONAL_SCORES))
                + f" | {_ci(d.get('latency_ticks'), 1)} | {windows} | "
                  f"{_ci(d.get('time_on_corrupted_pct'), 1)} |")
    add("")
    for grid in dict.fromkeys(c["grid"] for c in conditions):
        rows = [(c, d) for c in conditions if c["grid"] == grid for d in c.get("detection", [])]
        if rows:
            plot_roc(out / f"roc_{grid}.png", [
                (f"{c['group']}, {c['controller']}, {c['scenario']} ({c['selector']}): "
                 + f"{d['learner']} / {d['fault']}", d["roc"])
                for c, d in rows])
            add(f"![ROC {grid}](roc_{grid}.png)\n")
    if campaign["survival_criteria"]:
        _survival(add, campaign["survival_criteria"])
    for variant, criteria in campaign["survival_criteria_by_variant"].items():
        _survival(add, criteria, variant)
    for c in conditions:
        if c.get("table_i"):
            _table_i(out, add, c, pct)
    (out / "campaign.md").write_text("\n".join(lines))


def _survival(add, criteria, variant=""):
    verdict = lambda ok: "–" if ok is None else ("**yes**" if ok else "**no**")
    of = f" of `{variant}`" if variant else ""
    add(f"## Survival criteria{of} (issue #9; ebnn_drake/survival_criteria.py)\n")
    add(f"Over the ensemble's finished drives of the grids of variant `{variant}`.\n" if variant
        else "Over the ensemble's finished drives of the grids without a variant.\n")
    add("| criterion | drives | holds | value | broken by |")
    add("|---|---|---|---|---|")
    for r in criteria["drives"]:
        broken = "; ".join(r["broken"][:6]) + (f"; … ({len(r['broken'])})"
                                                if len(r["broken"]) > 6 else "")
        add(f"| {r['criterion']} | {r['drives']} | {verdict(r['pass'])} | {r['value']} | "
            f"{broken} |")
    add(f"\nPer learner and fault type on its own sensor, the worst condition's estimate "
        f"(every condition must have AUROC ≥ {MIN_AUROC} for the score the selector acts on, "
        "median latency ≤ 2 ticks and ≤ 1% of the material ticks on the faulted learner; "
        "the learner's own variance is checked against the same AUROC apart).\n")
    add("| learner | fault | conditions | AUROC selector (worst; the variance where the drives "
        "logged no selector score) | AUROC own variance (worst) "
        "| latency ticks (worst median) | time on corrupted % (worst) | holds | own variance "
        "holds |")
    add("|---|---|---|---|---|---|---|---|---|")
    worst = lambda r, name, digits: "–" if name not in r else (
        f"{r[name][0]:.{digits}f} ({r[name][1]})")
    for r in criteria["detection"]:
        add(f"| {r['learner']} | {r['fault']} | {r['conditions']} | "
            f"{worst(r, 'auroc_selector', 3)} | {worst(r, 'auroc_variance', 3)} | "
            f"{worst(r, 'latency_ticks', 1)} | {worst(r, 'time_on_corrupted_pct', 1)} | "
            f"{verdict(r['pass'])} | {verdict(r['variance_pass'])} |")
    rows = [r for r in criteria["detection"] if "false_alarm_pct" in r]
    if rows:
        add(f"\nWhere the score the selector acts on errs, in the worst condition: the "
            "material faulted ticks on which it still trusted the learner (missed), and the "
            "clean ticks on which it passed the learner over (false alarms), with those on which "
            f"the car was standing and those within {RECOVERY_S:g} s after a fault window on the "
            "sensor (% of the clean ticks).\n")
        add("| learner | fault | missed % (worst) | false alarms % (worst) | of them: car "
            f"standing | ≤ {RECOVERY_S:g} s after a window |")
        add("|---|---|---|---|---|---|")
        part = lambda r, name: "–" if r["false_alarm_parts"][name] is None else (
            f"{r['false_alarm_parts'][name]:.2f}")
        for r in rows:
            add(f"| {r['learner']} | {r['fault']} | {worst(r, 'missed_pct', 2)} | "
                f"{worst(r, 'false_alarm_pct', 2)} | {part(r, 'false_alarm_standing_pct')} | "
                f"{part(r, 'false_alarm_after_window_pct')} |")
    add("")


def _table_i(out, add, c, pct):
    name = f"{c['grid']}_{c['group']}_{c['controller']}_{c['scenario']}_{c['selector']}"
    add(f"## Table I: {c['grid']}, {c['group']}, {c['controller']} ({c['selector']}) on "
        f"{c['scenario']}\n")
    add(f"Usage (% of ticks), mean over {c['drives']} drives [{pct}% CI], the paper's "
        "beside it.\n")
    add("| lap block | GPS | left | right | fail-safe | paper (GPS / left / right) |")
    add("|---|---|---|---|---|---|")
    paper = {BLOCK_NAMES[k]: v for k, v in PAPER_TABLE_I.items()}
    for block, usage in c["table_i"].items():
        cells = " | ".join(_ci(usage[n], 1) for n in (*LEARNERS, "fail_safe"))
        reference = " / ".join(map(str, paper[block])) if block in paper else "–"
        add(f"| {block} | {cells} | {reference} |")
    if c.get("table_i_drops"):
        add(f"\nThe drops, paired within each drive (the faulted block's share less the clean "
            f"blocks', percentage points) [{pct}% CI]: " + "; ".join(
                f"{k} {_ci(d, 1)} ({d['verdict']})" for k, d in c["table_i_drops"].items())
            + ".\n")
    plot_table_i(out / f"table_i_{name}.png", c["table_i"], paper, LEARNERS,
                 f"Table I: {c['grid']}, {c['group']} ({c['selector']}), {c['drives']} drives "
                 f"of {len(c['learner_sets'])} learner set(s), {pct}% CI")
    add(f"\n![Table I](table_i_{name}.png)\n")
    key = next(iter(c["done"]))
    first = out / key
    summary = read_json(first / "summary.json")
    track = OvalTrack(TrackConfig(**summary["track"]))
    blocks = load_scenario_blocks(summary)
    plot_trajectory_blocks(out / f"trajectory_{name}.png", track, dict(np.load(first / "log.npz")),
                           blocks, LEARNERS,
                           f"{c['group']}, first drive: the path per lap block")
    add(f"![trajectory per lap block](trajectory_{name}.png)\n")
    if (first / "replay.html").exists():
        add(f"Replay: [{key}/replay.html]({key}/replay.html)\n")


def load_scenario_blocks(summary):
    """The lap blocks [(first, last, faulted sensors)] of a drive's scenario."""
    scenario = Scenario(summary["scenario"], summary["laps_target"],
                        [FaultWindow(**w) for w in summary["fault_windows"]])
    return scenario.lap_blocks()

