"""What MonitorConfig.gps_return_nearer changes in logged drives: the GPS monitor replayed on
each drive's fixes and controls without the rule ("default": the default before unseen10) and
with it, JSON on stdout: per
(campaign, grid, GPS fault) the material ticks, those not flagged either way, and the flags on
ticks without a GPS fault either way; and the drives whose flags change as [log, first changed
tick, changed ticks].

    python docs/results/gps_ramp/nearer_replay.py 'runs/campaigns/X/drives/*/*/*/log.npz' ...
"""

import collections
import glob
import json
import sys

import numpy as np

from ebnn_drake.campaign_metrics import fault_codes
from ebnn_drake.faults import fault_name
from ebnn_drake.monitor_replay import replay

NAMES = ("material", "missed_default", "missed_nearer", "nofault_flags_default",
         "nofault_flags_nearer")


def main(patterns):
    cells, changed = collections.defaultdict(lambda: np.zeros(len(NAMES), int)), []
    for path in sorted({p for pattern in patterns for p in glob.glob(pattern)}):
        log = dict(np.load(path))
        n = len(log["time"]) - 1
        codes = fault_codes(log, "gps", n)
        default, nearer = (replay(log["gps"], log["control"], **settings)[:n] > 0.5
                           for settings in ({"gps_return_nearer": False}, {"gps_return_nearer": True}))
        faults = sorted({fault_name("gps", c) for c in np.unique(codes[codes > 0])}) or ["none"]
        campaign, grid = path.split("/drives/")[0].split("/")[-1], path.split("/")[-4]
        material, no_fault = codes > 0, codes == 0
        cells[f"{campaign} {grid} {'+'.join(faults)}"] += [
            material.sum(), (material & ~default).sum(), (material & ~nearer).sum(),
            (no_fault & default).sum(), (no_fault & nearer).sum()]
        if (default != nearer).any():
            changed.append([path, int(np.argmax(default != nearer)),
                            int((default != nearer).sum())])
    print(json.dumps({"cells": {k: dict(zip(NAMES, map(int, v))) for k, v in sorted(cells.items())},
                      "changed": changed}, indent=1))


if __name__ == "__main__":
    main(sys.argv[1:])
