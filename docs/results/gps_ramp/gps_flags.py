"""GPS flags in the loop on ticks without a GPS fault scheduled, per (campaign, grid, selector
label), as JSON on stdout: drives, those ticks, and the flags on them (the GPS monitor's
`gps_suspect`), with the clean drives' own count.

    python docs/results/gps_ramp/gps_flags.py runs/campaigns/gps_ramp_unseen10 ...
"""

import collections
import json
import sys
from pathlib import Path

import numpy as np

from ebnn_drake.campaign_metrics import fault_codes


def main(roots):
    cells = collections.defaultdict(lambda: {"drives": 0, "no_fault_ticks": 0, "flags": 0})
    for root in map(Path, roots):
        for path in sorted((root / "drives").glob("*/*/*/log.npz")):
            log = dict(np.load(path))
            n = len(log["time"]) - 1
            no_fault = fault_codes(log, "gps", n) == 0
            label = json.loads((path.parent / "result.json").read_text())["selector"]
            cell = cells[f"{root.name} {path.parts[-4]} {label}"]
            cell["drives"] += 1
            cell["no_fault_ticks"] += int(no_fault.sum())
            cell["flags"] += int((no_fault & (log["gps_suspect"][:n, 0] > 0.5)).sum())
    print(json.dumps(dict(sorted(cells.items())), indent=1))


if __name__ == "__main__":
    main(sys.argv[1:])
