"""Held-out metrics of a learner and the uncertainty checks: does the predictive variance of
steering rise when the learner's own sensor has the paper's fault (``variance_ratio``), or any
fault the sensors can inject (``fault_sensitivity``)?"""

import math

import numpy as np
from sklearn.metrics import roc_auc_score

from ebnn_drake.config import CameraConfig, GpsConfig, TrackConfig
from ebnn_drake.dynamics import NUM_STATES
from ebnn_drake.fault_effects import CAMERA_EFFECTS, add_bars, gps_noise, off_track_position
from ebnn_drake.faults import CameraFault
from ebnn_drake.learning.inference import mc_predict_batch
from ebnn_drake.learning.models import MAP_SIZE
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
    """Copies of GPS rows with the position replaced as the GpsSensor's JUMP fault does; off
    ``track``, or for rows that carry their oval's map (a track-input GpsNet's) off that."""
    out = np.array(gps, copy=True)
    maps = out.shape[1] == NUM_STATES + MAP_SIZE
    for row in out:
        oval = OvalTrack(TrackConfig(*row[NUM_STATES:].tolist())) if maps else track
        row[:2] = off_track_position(oval, gps_config, rng.random(3))
    return out


def gray_bars(images, camera_config, rng):
    """Copies of images with the CameraSensor's gray bars at a random phase each."""
    return np.stack([add_bars(im, camera_config, rng.integers(camera_config.bar_period_px))
                     for im in images])


def each_reading(function, inputs, readings):
    """``function`` (a batch of readings -> the same under a fault) applied to each of the
    ``readings`` readings stacked in ``inputs`` (models, temporal context): a fault present on
    all of the learner's last readings."""
    if readings == 1:
        return function(inputs)
    return np.concatenate([function(part) for part in np.split(inputs, readings, -1)], -1)


def stale(inputs, readings):
    """The newest reading of each of ``inputs`` as all of its readings: a reading held."""
    return np.concatenate([np.split(inputs, readings, -1)[0]] * readings, -1)


def corrupt(learner, inputs, run_config, rng, readings=1):
    """The inputs under the learner's paper fault (GPS jump, or gray bars for a camera).
    ``run_config`` is the dataset's run Config as a dict (track and GPS geometry)."""
    if learner == "gps":
        track = OvalTrack(TrackConfig(**run_config.get("track", {})))
        gps = GpsConfig(**run_config.get("gps", {}))
        return each_reading(lambda x: gps_jump(x, track, gps, rng), inputs, readings)
    return each_reading(lambda x: gray_bars(x, CameraConfig(), rng), inputs, readings)


def variance_ratio(model, learner, inputs, run_config, rng, n_mc=10, clean=None):
    """Median steering variance (total, epistemic, aleatoric) under the fault over its clean
    median, on ``inputs``. ``clean`` is the clean Prediction if already computed."""
    clean = clean or mc_predict_batch(model, inputs, n_mc)
    faulted = mc_predict_batch(model, corrupt(learner, inputs, run_config, rng,
                                              model.readings), n_mc)
    fault = "gps_jump" if learner == "gps" else "gray_bars"
    result = {"fault": fault, "frames": len(inputs)}
    for name in ("variance", "epistemic", "aleatoric"):
        c = float(np.median(getattr(clean, name)[:, 0]))
        f = float(np.median(getattr(faulted, name)[:, 0]))
        result[name] = {"clean_median": c, "fault_median": f, "ratio": f / max(c, 1e-30)}
    result["ratio"] = result["variance"]["ratio"]
    return result


# fault_sensitivity's stale readings and drift: a fix or frame this many ticks old (0.5 s),
# a drift this many seconds after its onset.
STALE_TICKS = 10
DRIFT_AGE_S = 5.0


def faulted_inputs(learner, inputs, laps, run_config, rng, camera_config=None, readings=1):
    """{fault name: (rows, those rows' inputs under the fault)} for every fault the learner's
    sensor can have, as the sensors inject them (freeze/frozen: the reading STALE_TICKS
    earlier in the same lap; drift: DRIFT_AGE_S after its onset, in a random direction). With
    ``readings`` > 1 (inputs of stacked readings) the fault is on every one of them."""
    laps = np.asarray(laps)
    old = np.flatnonzero(np.r_[np.zeros(STALE_TICKS, bool),
                               laps[STALE_TICKS:] == laps[:-STALE_TICKS]])
    held = (old, stale(inputs[old - STALE_TICKS], readings))
    everything = np.arange(len(inputs))

    def on_all(function):
        return everything, each_reading(function, inputs, readings)

    if learner != "gps":
        c = camera_config or CameraConfig()
        out = {CameraFault(code).name.lower(): on_all(
            lambda x, effect=effect: np.stack([effect(im, c, rng) for im in x]))
            for code, effect in CAMERA_EFFECTS.items()}
        out["frozen"] = held
        return out
    c = GpsConfig(**run_config.get("gps", {}))
    angle = rng.uniform(0, 2 * np.pi, len(inputs))

    def drift(x):
        x = np.array(x, dtype=float)
        x[:, :2] += c.drift_rate_mps * DRIFT_AGE_S * np.c_[np.cos(angle), np.sin(angle)]
        return x.astype(inputs.dtype)

    track = OvalTrack(TrackConfig(**run_config.get("track", {})))
    return {
        "jump": on_all(lambda x: gps_jump(x, track, c, rng)),
        "freeze": held,
        "dropout": on_all(lambda x: np.full_like(x, np.nan)),
        "drift": on_all(drift),
        "noise": on_all(lambda x: np.stack([gps_noise(f, c, rng.standard_normal(3))
                                            for f in x]).astype(inputs.dtype)),
    }


def fault_sensitivity(model, learner, inputs, laps, run_config, rng, n_mc=10, density=None,
                      camera_config=None):
    """Per fault type of the learner's sensor: AUROC of the steering variance (and of its
    epistemic and aleatoric parts, and with the FeatureDensity ``density`` if given of its
    score and of ``variance_with_density``, the variance plus its ood_variance, as BnnPolicy
    outputs it with Config.density_variance) separating faulted from clean copies of the same
    held-out frames, and the ratio of their medians. A non-finite score (a NaN input) is the
    largest."""
    def scores(x):
        p = mc_predict_batch(model, x, n_mc)
        out = {part: getattr(p, part)[:, 0] for part in ("variance", "epistemic", "aleatoric")}
        if density is not None:
            out["density"] = density.score(model, x)
            out["variance_with_density"] = out["variance"] + density.ood_variance(
                out["density"])
        return out

    clean = scores(inputs)
    result = {}
    for fault, (rows, faulted) in faulted_inputs(learner, inputs, laps, run_config, rng,
                                                   camera_config, model.readings).items():
        entry = {"frames": len(rows), "auroc": {}, "median_ratio": {}}
        for part, values in scores(faulted).items():
            c = clean[part][rows]
            f = np.nan_to_num(values, nan=np.finfo(float).max, posinf=np.finfo(float).max)
            entry["auroc"][part] = float(roc_auc_score(
                np.r_[np.zeros(len(c)), np.ones(len(f))], np.r_[c, f]))
            with np.errstate(over="ignore"):  # A NaN input's score over a clean one: inf.
                entry["median_ratio"][part] = float(np.median(f) / max(np.median(c), 1e-30))
        result[fault] = entry
    return result
