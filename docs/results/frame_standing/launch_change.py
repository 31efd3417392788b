"""How much a live camera frame changes over the distance the car moves in one tick, from the
clean expert data (both cameras, consecutive ticks of each episode; every episode starts from
rest, so the launches give the slow ticks), as JSON on stdout:

    python docs/results/frame_standing/launch_change.py runs/datasets/ovals100

Per bin of travel (cm): pairs, and the mean absolute change (gray levels) at its minimum and
median; what the frame monitor's limit (frame_min_change_levels) and distance
(frame_min_travel_m) are set against."""

import itertools
import json
import sys

import numpy as np

from ebnn_drake.learning.dataset import open_dataset

BINS_CM = (0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 5.0, 100.0)


def pairs(dataset):
    """(N, 2): [travel m, mean absolute change] of consecutive frames, both cameras."""
    out = []
    for episode in dataset.episodes():
        d = dataset.load(("state", "left", "right"), episodes=[episode])
        travel = np.linalg.norm(np.diff(d["state"][:, :2].astype(float), axis=0), axis=1)
        for camera in ("left", "right"):
            change = np.abs(np.diff(d[camera].astype(np.int16), axis=0)).mean(axis=(1, 2, 3))
            out.append(np.c_[travel, change])
    return np.concatenate(out)


if __name__ == "__main__":
    r = pairs(open_dataset(sys.argv[1]))
    bins = []
    for lo, hi in itertools.pairwise(BINS_CM):
        inside = (r[:, 0] * 100 >= lo) & (r[:, 0] * 100 < hi)
        if inside.any():
            change = r[inside, 1]
            bins.append({"travel_cm": [lo, hi], "pairs": int(inside.sum()),
                         "min_levels": round(float(change.min()), 2),
                         "median_levels": round(float(np.median(change)), 2),
                         "min_levels_per_cm": round(float(np.min(change / (r[inside, 0] * 100))), 2)})
    print(json.dumps({"data": sys.argv[1], "pairs": len(r), "bins": bins}, indent=1))
