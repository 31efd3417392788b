"""Fault-detection and selection metrics of drives, and their cluster-bootstrap intervals.

Per drive (from its ``log.npz`` and ``summary.json``; every row is one 20 Hz tick, the last
row, whose control was never computed, left out):

- the learners' scores per tick: the variance the selector ranks by (``SelectorConfig.
  rank_by``), and the same part of its epistemic and aleatoric variance, beside which fault
  materially changes the reading of the learner's own sensor (``detection_ticks``);
- ``windows``: each fault window (a run of ticks whose scheduled fault code is non-zero) on a
  learner's sensor, from its first material tick (the onset): whether that learner was
  driving on the tick before, and if so the latency: ticks from the onset to the first tick
  it no longer drives (None: it drove to the window's end);
- ``corrupted``: per learner and fault type, the material ticks and how many of them the
  learner drove (and the faulted ticks that were not material);
- ``clean_ticks`` and ``clean_switches``: ticks with no fault scheduled on any sensor, and the
  selection changes between two such ticks in a row (false switches);
- the summary's laps, crash, lateral error and, for the ensemble, Table I usage, the ticks
  in the fail-safe stop and whether (and how long after the first fault) the car stood still.

A fault is *material* on a tick when the sensor's ``fault_deviation`` exceeds
MATERIAL_DEVIATION (docs/design.md §3): a fix frozen a tick ago, or a drift still inside the
GPS noise, changes nothing a detector could see, and is counted neither as a fault nor as
clean; so is a tick of a fault window on which an intermittent fault is absent (the reading
is unchanged, but the sensor is not in healthy operation). Logs from before
``fault_deviation`` count every faulted tick as material.

Where the selector passed a learner over on a clean tick (a false alarm of its score),
``detection_ticks`` says whether the car was standing (a camera of a standing car cannot show
that it is live) or the tick came within RECOVERY_S after a fault window on the sensor (a
monitor compares a reading with the last seconds of its stream).

Across drives the statistics are weighted by drive: a bootstrap resample is a weight vector
(how often each drive was drawn), so one function per metric serves the estimate (all weights
1) and every resample alike. Intervals resample training seeds, then drives within each drawn
seed (a two-stage cluster bootstrap; Davison & Hinkley 1997, §3.8), as percentile intervals.
"""

import numpy as np
from scipy.stats import mannwhitneyu
from sklearn.metrics import roc_curve

from ebnn_drake.config import TICK_S, MonitorConfig
from ebnn_drake.faults import SENSORS, fault_name
from ebnn_drake.results import logged_learners, mean_lap_time_s, standing
from ebnn_drake.study import usage_table
from ebnn_drake.systems.min_variance_selector import ranking

SCORES = ("variance", "epistemic", "aleatoric")
# Scores logged only by some drives: the learner's feature density (learning/density.py), a
# sensor monitor's ``suspect`` flag, and the ensemble's ``selector`` score: the variance it
# ranks by where it trusted the learner (``<learner>_trusted``), the largest value where it
# passed the learner over (suspect to the density gate or a monitor, above its fail-safe
# threshold, not finite). That last one is the detector the selector acts on. And the
# LearnerCrossCheck's ``disagreement``, where it was on.
DENSITY, MONITOR, SELECTOR, CROSS_CHECK = "density", "monitor", "selector", "cross_check"
OPTIONAL_SCORES = (DENSITY, MONITOR, SELECTOR, CROSS_CHECK)


# The fault_deviation beyond which a fault materially changes a reading: GPS, 4 standard
# deviations of the healthy receiver's noise (in position or yaw); a camera, a mean change of
# 2 gray levels (of 255) over the frame. Fixed before any method was compared.
MATERIAL_DEVIATION = {"gps": 4.0, "left": 2.0, "right": 2.0}
IMMATERIAL = -1  # detection_ticks' code of a faulted tick that is not material.
RECOVERY_S = MonitorConfig().gps_window_s


def fault_codes(arrays, sensor, n):
    """(ticks,) per tick: the fault code where a fault materially changes ``sensor``'s
    reading, IMMATERIAL where one is scheduled but absent or not material, 0 where none is
    scheduled."""
    present = arrays[f"{sensor}_fault_present"][:n, 0] > 0
    deviation = arrays.get(f"{sensor}_fault_deviation")
    material = present if deviation is None else present & (
        deviation[:n, 0] > MATERIAL_DEVIATION[sensor])
    codes = arrays[f"{sensor}_fault"][:n, 0].astype(int)
    return np.where(material, codes, np.where(present | (codes != 0), IMMATERIAL, 0))


def _after_window(scheduled, ticks):
    """(len(scheduled),) bool: within ``ticks`` after the end of a run of non-zero codes."""
    ended = np.flatnonzero((scheduled[:-1] != 0) & (scheduled[1:] == 0)) + 1
    after = np.zeros(len(scheduled), bool)
    for end in ended:
        after[end:end + ticks] = True
    return after & (scheduled == 0)


def _largest_if_not_finite(scores):
    return np.nan_to_num(scores, nan=np.finfo(float).max, posinf=np.finfo(float).max)


def detection_ticks(arrays, rank_by):
    """{learner: {"fault": (ticks,) fault_codes of its sensor, score: (ticks,)}} for the
    SCORES and, where the drive logged them, DENSITY, MONITOR, SELECTOR (then also the
    ticks the car was ``standing`` and those ``after_window``) and CROSS_CHECK. A non-finite
    score (NaN input) counts as the largest: the selector never picks it."""
    n = len(arrays["time"]) - 1
    ticks = {}
    stood = standing(arrays) if "state" in arrays else np.zeros(n, bool)
    for learner in logged_learners(arrays):
        entry = {"fault": fault_codes(arrays, learner, n)}
        for score in SCORES:
            values = ranking(arrays[f"{learner}_{score}"][:n], rank_by)
            entry[score] = np.nan_to_num(values, nan=np.finfo(float).max)
        if f"{learner}_density" in arrays:
            entry[DENSITY] = _largest_if_not_finite(arrays[f"{learner}_density"][:n, 0])
        if f"{learner}_suspect" in arrays:
            entry[MONITOR] = arrays[f"{learner}_suspect"][:n, 0]
        if f"{learner}_disagreement" in arrays:
            entry[CROSS_CHECK] = _largest_if_not_finite(arrays[f"{learner}_disagreement"][:n, 0])
        if f"{learner}_trusted" in arrays:
            entry[SELECTOR] = np.where(arrays[f"{learner}_trusted"][:n, 0] > 0.5,
                                       entry["variance"], np.finfo(float).max)
            entry["standing"] = stood
            entry["after_window"] = _after_window(arrays[f"{learner}_fault"][:n, 0],
                                                  round(RECOVERY_S / TICK_S))
        ticks[learner] = entry
    return ticks


def drive_metrics(arrays, summary, selector):
    """The JSON-able metrics of one drive (see the module docstring)."""
    n = len(arrays["time"]) - 1
    result = {"rank_by": selector.rank_by,
              "laps_completed": summary["laps_completed"], "laps_target": summary["laps_target"],
              "crashed": summary["crashed"], "crash_time_s": summary["crash_time_s"],
              "rms_lateral_error_m": summary["rms_lateral_error_m"],
              "mean_lap_time_s": mean_lap_time_s(summary),
              "realtime_factor": summary["realtime_factor"], "ticks": n}
    if "selected" not in arrays:
        return result
    selected = arrays["selected"][:n, 0].astype(int)
    learners = logged_learners(arrays)
    scheduled = {s: arrays[f"{s}_fault"][:n, 0] for s in SENSORS}
    clean = np.all([codes == 0 for codes in scheduled.values()], axis=0)
    # Only the lap blocks the drive reached (a crash or a short drive ends early).
    reached = {"usage": {"blocks": [b for b in summary["usage"]["blocks"] if b["ticks"]]}}
    codes = {learner: fault_codes(arrays, learner, n) for learner in learners}
    faulted = np.flatnonzero(~clean)
    stopped_at = summary.get("stopped_at_s")
    if all(w["unit"] == "laps" for w in summary.get("fault_windows", [])):
        # Table I's lap blocks mean something only where every fault window is lap-indexed.
        result["table_i"] = usage_table([reached])
    engaged = selected < 0
    result.update(
        fail_safe_ticks=int(np.count_nonzero(engaged)),
        # How far off the line the car got while the fail-safe stopped it (None: never).
        fail_safe_max_abs_lateral_m=float(np.abs(arrays["frenet"][:n, 1][engaged]).max())
        if engaged.any() else None,
        # Ticks the grip check braked while a learner steered (departure_grip_action "brake").
        grip_braked_ticks=int(np.count_nonzero((arrays["too_fast"][:n, 0] > 0.5) & ~engaged))
        if "too_fast" in arrays else 0,
        stopped_safely=bool(summary.get("stopped_safely", False)),
        # From the first tick with a fault scheduled to the car standing in the fail-safe.
        stop_after_onset_s=None if stopped_at is None or not faulted.size
        else float(stopped_at - arrays["time"][faulted[0]]),
        clean_ticks=int(clean.sum()),
        clean_switches=int(np.count_nonzero(clean[1:] & clean[:-1]
                                            & (selected[1:] != selected[:-1]))),
        corrupted=_corrupted(arrays, selected, codes, n),
        windows=[w for i, learner in enumerate(learners) for w in _windows(
            learner, i, scheduled[learner], codes[learner] > 0, selected)])
    return result


def _corrupted(arrays, selected, codes_of, n):
    """``codes_of``: {learner: its fault_codes}, in the learners' order."""
    table = {}
    for index, (learner, codes) in enumerate(codes_of.items()):
        scheduled = arrays[f"{learner}_fault"][:n, 0].astype(int)
        for code in np.unique(scheduled[codes != 0]):
            ticks = codes == code
            table.setdefault(learner, {})[fault_name(learner, code)] = {
                "faulted": int(ticks.sum()), "driven": int((ticks & (selected == index)).sum()),
                "immaterial": int(((codes == IMMATERIAL) & (scheduled == code)).sum())}
    return table


def _windows(learner, index, codes, material, selected):
    active = codes != 0
    starts = np.flatnonzero(active & ~np.concatenate([[False], active[:-1]]))
    for start in starts:
        end = start + (np.argmin(active[start:]) if not active[start:].all()
                       else len(active) - start)
        hits = np.flatnonzero(material[start:end])
        if not hits.size:
            continue  # The fault never changed the reading materially.
        onset = start + hits[0]
        driving = onset > 0 and selected[onset - 1] == index
        latency = None
        if driving:
            left = np.flatnonzero(selected[onset:end] != index)
            latency = int(left[0]) if left.size else None
        yield {"learner": learner, "fault": fault_name(learner, codes[start]),
               "onset_tick": int(onset), "ticks": int(end - onset),
               "driving_at_onset": bool(driving), "latency_ticks": latency}


# --- Across drives --------------------------------------------------------------------------

def bootstrap_weights(clusters, resamples, seed=0):
    """(resamples, drives) multiplicities of a two-stage bootstrap: ``clusters`` is a list of
    drive counts per training set (drives numbered set after set)."""
    rng = np.random.default_rng(seed)
    offsets = np.concatenate([[0], np.cumsum(clusters)[:-1]]).astype(int)
    weights = np.zeros((resamples, int(sum(clusters))))
    for row in weights:
        for c in rng.integers(len(clusters), size=len(clusters)):
            np.add.at(row, offsets[c] + rng.integers(clusters[c], size=clusters[c]), 1.0)
    return weights


def estimate(statistic, weights, confidence):
    """{"mean": statistic with every drive once, "low"/"high": percentile interval over the
    resampled ``weights`` rows, "n": drives}; None where the statistic is undefined."""
    point = statistic(np.ones(weights.shape[1]))
    if point is None or not np.isfinite(point):
        return {"mean": None, "low": None, "high": None, "n": int(weights.shape[1])}
    draws = np.array([statistic(w) for w in weights], dtype=float)
    draws = draws[np.isfinite(draws)]
    alpha = 100 * (1 - confidence) / 2
    low, high = np.percentile(draws, [alpha, 100 - alpha]) if draws.size else (None, None)
    return {"mean": float(point), "low": float(low), "high": float(high),
            "n": int(weights.shape[1])}


def weighted_mean(values):
    values = np.asarray(values, dtype=float)
    return lambda w: float(np.average(values, weights=w)) if w.sum() else np.nan


def pooled_ratio(numerators, denominators, scale=1.0):
    num, den = (np.asarray(v, dtype=float) for v in (numerators, denominators))
    return lambda w: scale * float(w @ num / (w @ den)) if w @ den > 0 else np.nan


def weighted_median(values, drive_of):
    """Median of ``values`` (one per window, np.inf for 'never'), each window counted as often
    as its drive was drawn."""
    values, drive_of = np.asarray(values, dtype=float), np.asarray(drive_of, dtype=int)
    order = np.argsort(values)
    values, drive_of = values[order], drive_of[order]

    def statistic(w):
        counts = w[drive_of]
        if counts.sum() == 0:
            return np.nan
        cumulative = np.cumsum(counts)
        return float(values[np.searchsorted(cumulative, 0.5 * cumulative[-1])])
    return statistic


def pooled_auroc(labels, scores, drive_of):
    """AUROC of ``scores`` for ``labels`` pooled over the ticks of weighted drives.

    With the Mann-Whitney counts U[i, j] (scipy.stats.mannwhitneyu: pairs of a positive tick
    of drive i above a negative tick of drive j, ties halved) the pooled AUROC of drive weights
    w is w U w / ((w P)(w N)) for P, N the drives' positive and negative counts: exact, and a
    resample costs a matrix product instead of a sort of every tick. With every weight 1 it is
    sklearn's roc_auc_score of all ticks."""
    labels, scores = np.asarray(labels, bool), np.asarray(scores, float)
    drive_of = np.asarray(drive_of, int)
    drives = range(drive_of.max() + 1 if drive_of.size else 0)
    pos = [scores[labels & (drive_of == d)] for d in drives]
    neg = [scores[~labels & (drive_of == d)] for d in drives]
    counts = np.array([[mannwhitneyu(p, q, method="asymptotic").statistic
                        if p.size and q.size else 0.0 for q in neg] for p in pos])
    n_pos, n_neg = np.array([len(p) for p in pos]), np.array([len(q) for q in neg])

    def statistic(w):
        w = w[:len(n_pos)]
        pairs = (w @ n_pos) * (w @ n_neg)
        return float(w @ counts @ w / pairs) if pairs > 0 else np.nan
    return statistic


def pooled_roc(labels, scores):
    """(false positive rates, true positive rates) over all ticks."""
    fpr, tpr, _ = roc_curve(np.asarray(labels, bool), np.asarray(scores, float))
    return fpr, tpr
