"""Frame flags on camera ticks without a camera fault, per drive of one or more campaigns,
as JSON on stdout: how many, how many of them while the car stood (|V_x| < 0.02 m/s), and the
drive's laps, crash and fail-safe share.

    python docs/results/frame_standing/flags.py runs/campaigns/grip_brake_ovals runs/campaigns/frame_standing
"""

import json
import sys
from pathlib import Path

import numpy as np

STANDING_MPS = 0.02


def drive(directory):
    log = np.load(directory / "log.npz")
    result = json.loads((directory / "result.json").read_text())
    standing = np.abs(log["state"][:, 4]) < STANDING_MPS
    out = {"laps": result["laps_completed"], "crashed": result["crashed"],
           "fail_safe_pct": round(100 * float(np.mean(log["selected"][:-1, 0] < 0)), 2)}
    for camera in ("left", "right"):
        flagged = (log[f"{camera}_suspect"][:, 0] > 0.5) & (log[f"{camera}_fault_present"][:, 0] < 0.5)
        out[f"{camera}_clean_flags"] = int(flagged.sum())
        out[f"{camera}_clean_flags_standing"] = int((flagged & standing).sum())
    return out


def campaign(root):
    drives = {str(d.parent.relative_to(root / "drives")): drive(d.parent)
              for d in sorted((root / "drives").glob("**/log.npz"))}
    flagged = [name for name, d in drives.items() if d["left_clean_flags"] + d["right_clean_flags"]]
    return {"drives": len(drives), "drives_with_a_clean_camera_flagged": len(flagged),
            "clean_flags": sum(d["left_clean_flags"] + d["right_clean_flags"] for d in drives.values()),
            "laps": sum(d["laps"] for d in drives.values()),
            "crashed": sum(d["crashed"] for d in drives.values()), "per_drive": drives}


if __name__ == "__main__":
    print(json.dumps({arg: campaign(Path(arg)) for arg in sys.argv[1:]}, indent=1))
