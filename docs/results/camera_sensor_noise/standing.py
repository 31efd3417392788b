"""A two-reading camera net's own uncertainty on held-out frames, by what the car did: the
variance as BnnPolicy outputs it (MC-dropout variance plus the density term) and the feature
density score, for frames of a moving car, a slow one, a standing one, and a frozen frame (the
frame STALE_TICKS earlier as both readings, as evaluate.faulted_inputs makes it).

    python docs/results/camera_sensor_noise/standing.py MODEL_DIR DATASET [LEARNER] > out.json

A frozen camera is only told apart by the learner itself if its score is high where the
standing car's is not: the standing car's frames repeat too, except for the sensor's noise.
"""

import json
import sys

import numpy as np
import torch
from sklearn.metrics import roc_auc_score

from ebnn_drake.learning.checkpoint import load_checkpoint, model_from_checkpoint
from ebnn_drake.learning.dataset import open_dataset, stack_history
from ebnn_drake.learning.density import FeatureDensity
from ebnn_drake.learning.evaluate import STALE_TICKS, stale
from ebnn_drake.learning.inference import mc_predict_batch
from ebnn_drake.learning.train import split_by_lap


def main(model_dir, dataset_dir, learner="left"):
    model = model_from_checkpoint(load_checkpoint(f"{model_dir}/checkpoint.pt"),
                                  model_dir).requires_grad_(False)
    density = FeatureDensity.load(model_dir)
    data = open_dataset(dataset_dir).load([learner, "lap", "episode", "state"])
    new = np.r_[True, data["episode"][1:] != data["episode"][:-1]]
    inputs = stack_history(data[learner], new, model.readings)
    _, val, _, _ = split_by_lap(data["lap"], 0.1)
    speed = np.hypot(data["state"][:, 4], data["state"][:, 5])
    rows = np.flatnonzero(val)
    old = rows[(rows >= STALE_TICKS) & (data["lap"][rows] == data["lap"][rows - STALE_TICKS])]
    torch.manual_seed(0)

    def score(x):
        variance = mc_predict_batch(model, x, 10).variance[:, 0]
        s = density.score(model, x)
        return variance + density.ood_variance(s), s

    clean_variance, clean_density = score(inputs[rows])
    frozen_variance, frozen_density = score(stale(inputs[old - STALE_TICKS], model.readings))
    at = {r: k for k, r in enumerate(rows)}
    groups = {"moving (>= 0.5 m/s)": speed[rows] >= 0.5,
              "slow (0.05-0.5 m/s)": (speed[rows] >= 0.05) & (speed[rows] < 0.5),
              "standing (< 0.05 m/s)": speed[rows] < 0.05}
    out = {"model": str(model_dir), "dataset": str(dataset_dir), "readings": model.readings,
           "groups": {}}
    for name, mask in groups.items():
        out["groups"][name] = {"frames": int(mask.sum()),
                               "variance_median": float(np.median(clean_variance[mask])),
                               "density_median": float(np.median(clean_density[mask]))}
    out["groups"]["frozen (all speeds)"] = {
        "frames": len(old), "variance_median": float(np.median(frozen_variance)),
        "density_median": float(np.median(frozen_density))}
    paired = np.array([at[r] for r in old])  # The same frames' own clean scores.
    auroc = lambda neg, pos: float(roc_auc_score(np.r_[np.zeros(len(neg)), np.ones(len(pos))],
                                                 np.r_[neg, pos]))
    out["frozen_vs_clean"] = {
        "variance_ratio_of_medians": float(np.median(frozen_variance)
                                           / np.median(clean_variance[paired])),
        "auroc_variance": auroc(clean_variance[paired], frozen_variance),
        "auroc_density": auroc(clean_density[paired], frozen_density)}
    standing, moving = groups["standing (< 0.05 m/s)"], groups["moving (>= 0.5 m/s)"]
    out["standing_vs_moving"] = {
        "auroc_variance": auroc(clean_variance[moving], clean_variance[standing]),
        "auroc_density": auroc(clean_density[moving], clean_density[standing])}
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main(*sys.argv[1:])
