"""Held-out metrics of a learner and the uncertainty check: does the predictive variance of
steering rise when the learner's own sensor has the paper's fault?"""

import math

import numpy as np

from ebnn_drake.config import CameraConfig, GpsConfig, TrackConfig
from ebnn_drake.fault_effects import add_bars, off_track_position
from ebnn_drake.learning.inference import mc_predict_batch
from ebnn_drake.track import OvalTrack

OUTPUT_NAMES = ("steer", "throttle")


def _per_output(values):
    return {name: float(v) for name, v in zip(OUTPUT_NAMES, values)}


def prediction_metrics(prediction, labels):
    """RMSE, Gaussian NLL (with the total predictive variance) and the fraction of errors
    within 1 and 2 predictive standard deviations, per output."""
    error = labels - prediction.mean
    variance = np.maximum(prediction.variance, 1e-12)
    z = np.abs(error) / np.sqrt(variance)
    nll = 0.5 * (np.log(2 * math.pi * variance) + error ** 2 / variance)
    return {"val_rmse": _per_output(np.sqrt((error ** 2).mean(0))),
            "val_nll": _per_output(nll.mean(0)),
            "within_1sigma": _per_output((z < 1).mean(0)),
            "within_2sigma": _per_output((z < 2).mean(0))}


def gps_jump(gps, track, gps_config, rng):
    """Copies of GPS rows with the position replaced as the GpsSensor's JUMP fault does."""
    out = np.array(gps, copy=True)
    for row in out:
        row[:2] = off_track_position(track, gps_config, rng.random(3))
    return out


def gray_bars(images, camera_config, rng):
    """Copies of images with the CameraSensor's gray bars at a random phase each."""
    return np.stack([add_bars(im, camera_config, rng.integers(camera_config.bar_period_px))
                     for im in images])


def corrupt(learner, inputs, run_config, rng):
    """The inputs under the learner's paper fault (GPS jump, or gray bars for a camera).
    ``run_config`` is the dataset's run Config as a dict (track and GPS geometry)."""
    if learner == "gps":
        track = OvalTrack(TrackConfig(**run_config.get("track", {})))
        return gps_jump(inputs, track, GpsConfig(**run_config.get("gps", {})), rng)
    return gray_bars(inputs, CameraConfig(), rng)


def variance_ratio(model, learner, inputs, run_config, rng, n_mc=10, clean=None):
    """Median steering variance (total, epistemic, aleatoric) under the fault over its clean
    median, on ``inputs``. ``clean`` is the clean Prediction if already computed."""
    clean = clean or mc_predict_batch(model, inputs, n_mc)
    faulted = mc_predict_batch(model, corrupt(learner, inputs, run_config, rng), n_mc)
    fault = "gps_jump" if learner == "gps" else "gray_bars"
    result = {"fault": fault, "frames": len(inputs)}
    for name in ("variance", "epistemic", "aleatoric"):
        c = float(np.median(getattr(clean, name)[:, 0]))
        f = float(np.median(getattr(faulted, name)[:, 0]))
        result[name] = {"clean_median": c, "fault_median": f, "ratio": f / max(c, 1e-30)}
    result["ratio"] = result["variance"]["ratio"]
    return result
