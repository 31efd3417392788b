"""frame_travel's drives against the same drives without the rule, as JSON on stdout:

    python docs/results/frame_travel/compare.py

(after the campaigns its README names). Per drive pair: crashed, laps, % of ticks in the
fail-safe, and for each camera its material faulted ticks driven and its frame flags on ticks
with no fault on it; per (set, camera) the worst condition's share of the frozen camera's
material ticks driven (the campaign's own time_on_corrupted_pct)."""

import glob
import json
from pathlib import Path

import numpy as np

from ebnn_drake.campaign_metrics import fault_codes

RUNS = Path("runs/campaigns")
BASELINES = {"unseen3": "fault_matrix_unseen3_timing", "unseen4": "fault_matrix_unseen4_timing",
             "unseen_stop": "fault_matrix_release"}
CAMERAS = {"left": 1, "right": 2}


def the_set(grid):
    return grid if grid == "unseen_stop" else grid.split("_")[0]


def baseline_grid(grid):
    return grid if grid == "unseen_stop" else grid.split("_", 1)[1]


def drive_metrics(directory):
    log = dict(np.load(directory / "log.npz"))
    result = json.loads((directory / "result.json").read_text())
    selected = log["selected"][:-1, 0]
    out = {"crashed": result["crashed"], "laps": result["laps_completed"],
           "fail_safe_pct": round(100 * float(np.mean(selected < 0)), 2)}
    for camera, index in CAMERAS.items():
        codes = fault_codes(log, camera, len(selected))
        material, clean = codes > 0, codes == 0
        flagged = log[f"{camera}_suspect"][:-1, 0] > 0.5
        out[f"{camera}_material_driven"] = int(np.sum(material & (selected == index)))
        out[f"{camera}_flags_on_clean"] = int(np.sum(clean & flagged))
        out[f"{camera}_clean_ticks"] = int(clean.sum())
    return out


def frozen_driven(campaign, set_name=None):
    """{(set, grid, scenario, camera): % of the frozen camera's material ticks it drove}."""
    out = {}
    for condition in json.loads((RUNS / campaign / "campaign.json").read_text())["conditions"]:
        grid = condition["grid"] if set_name is None else f"{set_name}_{condition['grid']}"
        for d in condition.get("detection") or []:
            value = d["time_on_corrupted_pct"]
            value = value["mean"] if isinstance(value, dict) else value
            if d["fault"] == "frozen" and value is not None:
                out[(the_set(grid), grid, condition["scenario"], d["learner"])] = value
    return out


def main():
    pairs = []
    for path in sorted(glob.glob(str(RUNS / "frame_travel/drives/*/shipped/*/log.npz"))):
        rule = Path(path).parent
        grid = rule.parts[-3]
        base = (RUNS / BASELINES[the_set(grid)] / "drives" / baseline_grid(grid) / "shipped"
                / rule.name)
        pairs.append({"grid": grid, "drive": rule.name, "with": drive_metrics(rule),
                      "without": drive_metrics(base)})
    rule = frozen_driven("frame_travel")
    base = {**frozen_driven(BASELINES["unseen3"], "unseen3"),
            **frozen_driven(BASELINES["unseen4"], "unseen4"),
            **{k: v for k, v in frozen_driven(BASELINES["unseen_stop"]).items()
               if k[0] == "unseen_stop"}}
    worst = {}
    for key, value in rule.items():
        if key in base:
            name = f"{key[0]} {key[3]}"
            was, now = worst.get(name, (0.0, 0.0))
            worst[name] = (max(was, base[key]), max(now, value))
    counts = [k for k in pairs[0]["with"] if k not in ("crashed", "laps", "fail_safe_pct")]
    totals = {side: {k: sum(p[side][k] for p in pairs) for k in counts}
              for side in ("with", "without")}
    print(json.dumps({
        "drive_pairs": len(pairs),
        "pairs_that_differ": [p for p in pairs if p["with"] != p["without"]],
        "crashed": {s: sum(p[s]["crashed"] for p in pairs) for s in ("with", "without")},
        "totals": totals,
        "frozen_driven_pct_worst_condition": {k: {"without": round(v[0], 1), "with": round(v[1], 1)}
                                              for k, v in sorted(worst.items())}}, indent=1))


if __name__ == "__main__":
    main()
