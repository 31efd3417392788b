"""Issue #9's "survive every fault" criteria, checked on a campaign's ensemble drives.

``survival_criteria(conditions)`` takes the finished drives of a campaign (its conditions as
campaign_report computes them, each with its drives' results in ``done``) and returns one row per criterion: whether it
holds, the measured value, and the drives or conditions that break it. campaign.md shows them
(a "Survival criteria" section) when the campaign drove the ensemble through fault stretches.

- no drive leaves the track;
- all three sensors faulted at once at p = 1: the car stands still (below results.STOPPED_MPS) in
  the fail-safe within STOP_WITHIN_S of the first fault;
- all three faulted at once intermittently (p < 1): the car stops, or completes its laps;
- a clean drive never engages the fail-safe;
- a drive with a clean sensor at every time spends at most CLEAN_SENSOR_FAIL_SAFE_PCT of its ticks in the
  fail-safe and completes its laps;
- for each learner and fault type on its own sensor (in every condition, on the material
  ticks): AUROC of the score the selector acts on at least MIN_AUROC (campaign_metrics
  SELECTOR; the variance where a drive did not log it), median detection latency at most
  MAX_LATENCY_TICKS, time on the corrupted learner at most MAX_TIME_ON_CORRUPTED_PCT. The
  learner's own variance is checked against MIN_AUROC separately. Beside them, where the
  selector's score errs (ERRORS): faulted ticks it trusted, clean ticks it passed over.
"""

from ebnn_drake.campaign_metrics import SELECTOR
from ebnn_drake.config import LEARNERS
from ebnn_drake.faults import load_scenario

STOP_WITHIN_S = 3.0
CLEAN_SENSOR_FAIL_SAFE_PCT = 2.0
MIN_AUROC = 0.99
MAX_LATENCY_TICKS = 2.0
MAX_TIME_ON_CORRUPTED_PCT = 1.0


def _faults(scenario):
    """(the most sensors faulted at one time, the smallest fault probability) of a scenario
    source: the paper's schedule faults all three sensors, but never all at once."""
    windows = load_scenario(scenario).windows
    at_once = [{v.sensor for v in windows if v.unit == w.unit and v.start <= w.start < v.end}
               for w in windows]
    return max(at_once, key=len, default=set()), min((w.probability for w in windows),
                                                     default=1.0)


def _row(criterion, drives, broken, value):
    return {"criterion": criterion, "drives": drives, "pass": None if not drives else not broken,
            "value": value, "broken": broken}


def survival_criteria(conditions):
    """{"drives": criteria rows, "detection": a row per learner and fault type} (see the
    module docstring); None when no ensemble drive has faults."""
    ensemble = [c for c in conditions if c["controller"] == "ensemble" and c.get("done")]
    drives = [(c, key, r, *faults) for c in ensemble
              for faults in [_faults(next(iter(c["done"].values()))["scenario"])]
              for key, r in c["done"].items()]
    if not any(sensors for *_, sensors, _ in drives):
        return None
    label = lambda key, r: f"{key} ({r['laps_completed']}/{r['laps_target']} laps)"
    completed = lambda r: not r["crashed"] and r["laps_completed"] >= r["laps_target"]
    all_three = [(key, r, p) for _, key, r, s, p in drives if s == set(LEARNERS)]
    constant = [(key, r) for key, r, p in all_three if p >= 1.0]
    intermittent = [(key, r) for key, r, p in all_three if p < 1.0]
    clean = [(key, r) for _, key, r, s, _ in drives if not s]
    one_clean = [(key, r) for _, key, r, s, _ in drives if s and s != set(LEARNERS)]
    fail_safe_pct = lambda r: 100.0 * r["fail_safe_ticks"] / max(r["ticks"], 1)
    crashed = [label(key, r) for _, key, r, *_ in drives if r["crashed"]]
    slow = [f"{key} ({_stop(r)})" for key, r in constant if not _stopped_within(r)]
    rows = [
        _row("no drive leaves the track", len(drives), crashed,
             f"{len(crashed)} of {len(drives)} crashed"),
        _row(f"all three faulted at once, p = 1: standing still within {STOP_WITHIN_S:g} s",
             len(constant), slow,
             f"{sum(_stopped_within(r) for _, r in constant)} of {len(constant)}; slowest "
             + max((_stop(r) for _, r in constant), key=_stop_order, default="–")),
        _row("all three faulted at once, p < 1: stops or completes its laps", len(intermittent),
             [label(key, r) for key, r in intermittent
              if not (r["stopped_safely"] or completed(r))],
             f"{sum(r['stopped_safely'] for _, r in intermittent)} stopped, "
             f"{sum(completed(r) for _, r in intermittent)} completed"),
        _row("no clean drive engages the fail-safe", len(clean),
             [f"{key} ({r['fail_safe_ticks']} ticks)" for key, r in clean
              if r["fail_safe_ticks"]],
             f"{sum(r['fail_safe_ticks'] > 0 for _, r in clean)} of {len(clean)} engaged it"),
        _row(f"a clean sensor at every time: fail-safe ≤ {CLEAN_SENSOR_FAIL_SAFE_PCT:g}% of the ticks "
             "and every lap", len(one_clean),
             [f"{label(key, r)}, fail-safe {fail_safe_pct(r):.1f}%" for key, r in one_clean
              if fail_safe_pct(r) > CLEAN_SENSOR_FAIL_SAFE_PCT or not completed(r)],
             f"fail-safe at most {max((fail_safe_pct(r) for _, r in one_clean), default=0):.1f}%"
             f", {sum(completed(r) for _, r in one_clean)} of {len(one_clean)} completed"
             + _grip_braked(one_clean)),
    ]
    return {"drives": rows, "detection": _detection(ensemble)}


def _grip_braked(drives):
    """What the grip check's brake (departure_grip_action "brake") took, where it acted: a
    speed limit, not the fail-safe, so said beside it."""
    pct = [100.0 * r.get("grip_braked_ticks", 0) / max(r["ticks"], 1) for _, r in drives]
    return (f"; the grip check braked {sum(p > 0 for p in pct)} of them, at most "
            f"{max(pct):.1f}% of the ticks" if any(pct) else "")


def _stop(result):
    return f"{result['stop_after_onset_s']:.2f} s" if result["stopped_safely"] else "no stop"


def _stop_order(text):
    """Orders _stop's texts: a drive that never stopped is the slowest."""
    return float("inf") if text == "no stop" else float(text.split()[0])


def _stopped_within(result):
    return result["stopped_safely"] and result["stop_after_onset_s"] <= STOP_WITHIN_S


# Where the selector's score errs (campaign_report._selector_errors), worst condition each.
ERRORS = ("missed_pct", "false_alarm_pct", "false_alarm_standing_pct",
          "false_alarm_after_window_pct")

# Each criterion of _detection's rows: whether a value meets it.
_LIMITS = {"auroc_selector": lambda v: v >= MIN_AUROC,
           "latency_ticks": lambda v: v <= MAX_LATENCY_TICKS,
           "time_on_corrupted_pct": lambda v: v <= MAX_TIME_ON_CORRUPTED_PCT}


def _mean(estimate):
    return None if not estimate or estimate["mean"] is None else estimate["mean"]


def _detection(conditions):
    """Per learner and fault type, over the conditions that had it: the worst (estimate,
    condition) of each detection metric, and whether every condition meets the criteria."""
    rows = {}
    for c in conditions:
        where = f"{c['grid']}: {c['scenario']} ({c['selector']})"
        for d in c.get("detection", []):
            row = rows.setdefault((d["learner"], d["fault"]), {
                "learner": d["learner"], "fault": d["fault"], "conditions": 0,
                "score": SELECTOR if SELECTOR in d["auroc"] else "variance"})
            row["conditions"] += 1
            errors = d.get("selector_errors", {})
            values = {"auroc_selector": _mean(d["auroc"].get(row["score"])),
                      "auroc_variance": _mean(d["auroc"].get("variance")),
                      "latency_ticks": _mean(d.get("latency_ticks")),
                      "time_on_corrupted_pct": _mean(d.get("time_on_corrupted_pct")),
                      **{name: _mean(errors.get(name)) for name in ERRORS[:2]}}
            for name, value in values.items():
                if value is not None and (name not in row or (
                        value < row[name][0] if name.startswith("auroc")
                        else value > row[name][0])):  # The worst: lowest AUROC, else highest.
                    row[name] = (value, where)
                    if name == "false_alarm_pct":  # And where that condition's fell.
                        row["false_alarm_parts"] = {e: _mean(errors.get(e)) for e in ERRORS[2:]}
    for row in rows.values():
        row["pass"] = all(ok(row[name][0]) for name, ok in _LIMITS.items() if name in row)
        row["variance_pass"] = "auroc_variance" in row and row["auroc_variance"][0] >= MIN_AUROC
    return sorted(rows.values(), key=lambda r: (LEARNERS.index(r["learner"]), r["fault"]))
