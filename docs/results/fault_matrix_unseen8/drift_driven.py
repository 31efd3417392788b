"""Where a drifting GPS fix is still driven: for each log's material GPS-fault ticks on which
the selector drove the GPS net (campaign_metrics.fault_codes' materiality), the
deviation, the fix's position error and the ticks since the first material tick of its run.

    python docs/results/fault_matrix_unseen8/drift_driven.py 'GLOB' [...] > drift_driven.json
"""

import glob
import json
import sys

import numpy as np

from ebnn_drake.campaign_metrics import fault_codes
from ebnn_drake.config import LEARNERS


def driven(pattern):
    rows, material_ticks, runs = [], 0, 0
    for path in sorted(glob.glob(pattern)):
        z = dict(np.load(path))
        deviation = z["gps_fault_deviation"][:, 0]
        material = fault_codes(z, "gps", len(deviation)) > 0
        onsets = np.flatnonzero(material & ~np.r_[False, material[:-1]])
        error_mm = 1000 * np.hypot(*(z["gps"][:, :2] - z["state"][:, :2]).T)
        material_ticks, runs = material_ticks + int(material.sum()), runs + len(onsets)
        for k in np.flatnonzero(material & (z["selected"][:, 0] == LEARNERS.index("gps"))):
            rows.append({"log": path, "tick": int(k), "deviation_stds": float(deviation[k]),
                         "fix_error_mm": float(error_mm[k]),
                         "ticks_since_run_onset": int(k - onsets[onsets <= k].max())})
    return {"logs": pattern, "material_ticks": material_ticks, "material_runs": runs,
            "driven": len(rows),
            "fix_error_mm_range": [min((r["fix_error_mm"] for r in rows), default=None),
                                   max((r["fix_error_mm"] for r in rows), default=None)],
            "ticks_since_run_onset_max": max((r["ticks_since_run_onset"] for r in rows),
                                             default=None),
            "ticks": rows}


if __name__ == "__main__":
    print(json.dumps([driven(p) for p in sys.argv[1:]], indent=1))
