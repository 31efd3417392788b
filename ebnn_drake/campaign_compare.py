"""Two campaigns' drives of the same grids side by side: did a setting change what it was
meant to, and break nothing that held (the rule a spec under docs/results fixes before a
default changes).

    python -m ebnn_drake.campaign_compare BASE_SPEC BASE_OUT NEW_SPEC NEW_OUT [--prefix P]
        [--base-prefix Q] [--selector S --base-selector R]

The new campaign's grid ``P<name>`` is compared with the base's ``Q<name>`` (no prefixes: the
same names; one campaign with itself: the grids of one name and another, or with
``--selector`` and ``--base-selector`` the drives of one selector label, ``min_variance0``
say, and another). Only conditions
(grid, controller, scenario) with finished drives on both sides are compared; the others are
listed as ``not_compared``, so a screen of a few scenarios loses nothing it did not drive, and
``unpaired_drives`` counts the drives of a compared condition on one side only (an unfinished
campaign). Prints JSON: each survival criterion
and detection pair (ebnn_drake/survival_criteria.py) on both sides, those that hold in the
base and not in the new (``lost``) and the reverse (``gained``), Table I's drops where the
grids have them, and every drive that is not the same drive on both sides (its crash, laps,
shares of ticks in the fail-safe and braked by the grip check, and widest lateral error).
"""

import argparse
import json
from pathlib import Path

from ebnn_drake.campaign import load_spec, plan
from ebnn_drake.campaign_report import condition_metrics
from ebnn_drake.files import read_json
from ebnn_drake.survival_criteria import survival_criteria

# A drive is the same drive on both sides where these of its result.json are equal.
SAME = ("crashed", "laps_completed", "fail_safe_ticks", "grip_braked_ticks", "corrupted",
        "windows", "rms_lateral_error_m")
# What a drive recorded before a SAME key existed had it as this.
BEFORE = {"grip_braked_ticks": 0}
PAIR_VALUES = ("auroc_selector", "auroc_variance", "latency_ticks", "time_on_corrupted_pct")


def load(spec_path, out):
    """(the conditions of a campaign's spec with their finished drives, its out directory)."""
    spec = load_spec(spec_path)
    return condition_metrics(out, spec, plan(spec, out)), Path(out)


def compare(base, new, prefix="", base_prefix="", selector=None, base_selector=None):
    """``base``, ``new``: load()'s (conditions, out) of each campaign; returns the dict the
    module docstring describes."""
    (base, base_out), (new, new_out) = base, new
    prefixes = {"base": (base_prefix, base_selector), "new": (prefix, selector)}
    base, new = ([dict(c, grid=c["grid"][len(p):]) for c in conditions
                  if c["grid"].startswith(p) and label in (None, c["selector"])]
                 for conditions, (p, label) in ((base, prefixes["base"]),
                                                (new, prefixes["new"])))
    driven = {side: {_condition_key(c) for c in conditions if c["done"]}
              for side, conditions in (("base", base), ("new", new))}
    both = driven["base"] & driven["new"]
    sides = {"base": [c for c in base if _condition_key(c) in both],
             "new": [c for c in new if _condition_key(c) in both]}
    grids = {grid for grid, *_ in both}
    criteria = {side: survival_criteria(conditions) or {"drives": [], "detection": []}
                for side, conditions in sides.items()}
    rows = {"drives": _side_by_side(criteria, "drives", lambda r: r["criterion"]),
            "detection": _side_by_side(criteria, "detection",
                                       lambda r: f"{r['learner']} {r['fault']}")}
    outs = {"base": base_out, "new": new_out}
    drives = {side: {_drive_key(key, *prefixes[side]): (outs[side] / key, r)
                     for c in conditions for key, r in c["done"].items()}
              for side, conditions in sides.items()}
    paired = sorted(set(drives["base"]) & set(drives["new"]))
    differ = [{"drive": key, **{side: _drive(*drives[side][key]) for side in drives}}
              for key in paired
              if any(drives["base"][key][1].get(k, BEFORE.get(k))
                     != drives["new"][key][1].get(k, BEFORE.get(k)) for k in SAME)]
    return {"grids": sorted(grids), **rows,
            "lost": [name for part in rows.values() for name, r in part.items()
                     if r["base"]["pass"] and not r["new"]["pass"]],
            "gained": [name for part in rows.values() for name, r in part.items()
                       if r["new"]["pass"] and not r["base"]["pass"]],
            "table_i_drops": _table_i_drops(sides),
            "drive_pairs": len(paired), "drives_that_differ": differ,
            "unpaired_drives": {side: len(set(drives[side]) - set(paired)) for side in drives},
            "not_compared": {side: sorted(" ".join(k) for k in driven[side] - both)
                             for side in driven}}


def _condition_key(condition):
    """What makes a condition the same on both sides (its selector may be what changed)."""
    return condition["grid"], condition["controller"], condition["scenario"]


def _side_by_side(criteria, part, name):
    rows = {}
    for side in ("base", "new"):
        for r in criteria[side][part]:
            values = {"pass": r["pass"]}
            values.update({"value": r["value"]} if part == "drives" else
                          {k: r[k][0] for k in PAIR_VALUES if r.get(k)})
            rows.setdefault(name(r), {"base": {"pass": None}, "new": {"pass": None}})[side] = values
    return rows


def _drive_key(key, prefix, selector=None):
    """``drives/<grid>/<set>/<drive>`` with the grid's prefix taken off (and the selector's
    label from the drive's name, where one is compared with another)."""
    _, grid, *rest = Path(key).parts
    if selector:
        rest[-1] = rest[-1].replace(f"_{selector}_s", "_s")
    return "/".join([grid[len(prefix):], *rest])


def _drive(directory, result):
    ticks = max(result["ticks"], 1)
    summary = read_json(directory / "summary.json") or {}
    return {"crashed": result["crashed"], "laps": result["laps_completed"],
            "fail_safe_pct": round(100 * result.get("fail_safe_ticks", 0) / ticks, 2),
            "grip_braked_pct": round(100 * result.get("grip_braked_ticks", 0) / ticks, 2),
            "max_abs_lateral_error_m": summary.get("max_abs_lateral_error_m")}


def _table_i_drops(sides):
    drops = {}
    for side, conditions in sides.items():
        for c in conditions:
            for name, drop in (c.get("table_i_drops") or {}).items():
                drops.setdefault(f"{c['grid']} {c['scenario']}: {name}", {})[side] = drop
    return drops


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    for side in ("base", "new"):
        parser.add_argument(f"{side}_spec", help=f"the {side} campaign's spec")
        parser.add_argument(f"{side}_out", help=f"the {side} campaign's out directory")
    parser.add_argument("--prefix", default="",
                        help="the new campaign's grids are the base's with this prefix")
    parser.add_argument("--base-prefix", default="", help="... the base's with this one")
    parser.add_argument("--selector", help="the new side's drives of this selector label only")
    parser.add_argument("--base-selector", help="... the base's of this one")
    args = parser.parse_args(argv)
    print(json.dumps(compare(load(args.base_spec, args.base_out),
                             load(args.new_spec, args.new_out), args.prefix,
                             args.base_prefix, args.selector, args.base_selector), indent=1))


if __name__ == "__main__":
    main()
