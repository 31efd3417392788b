"""Feature density: a learner's second uncertainty score, beside its predictive variance.

How far the learner's first-layer activations for an observation lie from those of its clean
training frames: the squared Mahalanobis distance under one Gaussian fitted to them (Lee et
al. 2018, "A simple unified framework for detecting out-of-distribution samples"), in units of
its threshold, the FAIL_SAFE_QUANTILE quantile of the same distance on the held-out clean laps.
1.0 is the threshold: above it the observation is *out of distribution* and, with
``SelectorConfig.density_gate``, the selector passes the learner over. Nothing about any fault
goes into it: it is fitted on clean frames only, like the learner itself.

The score also enters the learner's own variance (``Config.density_variance``, BnnPolicy):
``ood_variance`` is PRIOR_VARIANCE times the probability that the observation is out of the
training distribution (``ood_probability``), added to the MC-dropout epistemic variance. Far
from its training data a learner knows no more of the control than its range, and says so.

The first layer because that is where a corrupted image still differs from every clean one;
deeper features are trained to keep only what steers, and a blacked-out or blurred frame
lands among the clean ones there (docs/design.md §10 has the measurement per layer). The
layer is run without dropout (its expected mask): the score is deterministic. A camera net's
activations are pooled per channel (mean and max over the image).

Stored beside the weights as ``density.npz`` (``ebnn-drake calibrate`` and ``train`` write it).
"""

import zipfile
from pathlib import Path

import numpy as np
import torch
from sklearn.covariance import LedoitWolf

from ebnn_drake.learning.calibration import FAIL_SAFE_QUANTILE
from ebnn_drake.learning.checkpoint import CheckpointError
from ebnn_drake.learning.concrete_dropout import ConcreteDropout
from ebnn_drake.learning.models import GpsNet, members_of

DENSITY = "density.npz"
# Training frames the Gaussian is fitted to (a seeded random subset when there are more).
FIT_FRAMES = 6000
# The variance of a control drawn uniformly from its range [-1, 1]: what a learner knows of
# the control for an observation unlike all it was trained on.
PRIOR_VARIANCE = 1.0 / 3.0


def first_layer_activations(model, x):
    """(N, F) first-layer activations (float32 tensor) of ``model`` (a DeepEnsemble: its first
    member) for a batch tensor ``x``, without dropout; a camera net's pooled per channel.
    Plain torch on tensors, so the ONNX export traces it into the MC graph
    (learning/onnx_inference.py)."""
    net = members_of(model)[0]
    h = net.normalized(x)
    if isinstance(net, GpsNet):
        layers = net.body[:2]
    else:
        pool = next(i for i, m in enumerate(net.features) if isinstance(m, torch.nn.MaxPool2d))
        layers = net.features[:pool + 1]
    for layer in layers:
        h = layer.layer(h) if isinstance(layer, ConcreteDropout) else layer(h)
    if h.dim() == 4:
        h = torch.cat([h.mean((2, 3)), h.amax((2, 3))], 1)
    return h


def first_layer(model, x, chunk=512):
    """(N, F) float64 first_layer_activations of ``model`` for a batch ``x`` (array or
    tensor), ``chunk`` observations at a time."""
    x = torch.as_tensor(np.ascontiguousarray(x)) if isinstance(x, np.ndarray) else x
    with torch.inference_mode():
        parts = [first_layer_activations(model, x[start:start + chunk]).double()
                 for start in range(0, len(x), chunk)]
    return torch.cat(parts).numpy()


class FeatureDensity:
    """The Gaussian of a learner's clean first-layer activations and its threshold."""

    def __init__(self, mean, precision, threshold):
        self.mean = np.asarray(mean, dtype=np.float64)
        self.precision = np.asarray(precision, dtype=np.float64)
        self._precision32 = self.precision.astype(np.float32)
        self.threshold = float(threshold)

    @classmethod
    def fit(cls, model, train_inputs, held_out_inputs, seed=0):
        """Fitted to (at most FIT_FRAMES of) ``train_inputs``, its threshold from
        ``held_out_inputs`` (clean frames the learner was not trained on)."""
        rng = np.random.default_rng(seed)
        if len(train_inputs) > FIT_FRAMES:
            train_inputs = train_inputs[np.sort(rng.choice(len(train_inputs), FIT_FRAMES,
                                                           replace=False))]
        gaussian = LedoitWolf().fit(first_layer(model, train_inputs))
        density = cls(gaussian.location_, gaussian.precision_, 1.0)
        density.threshold = float(np.quantile(density.distance(first_layer(
            model, held_out_inputs)), FAIL_SAFE_QUANTILE))
        return density

    def distance(self, features):
        """Squared Mahalanobis distances (N,) of first-layer activations (N, F). The product
        in float32 (the precision is stored so): for the GPS net's 1024 features, reading a
        float64 matrix each tick took as long as the rest of its MC pass."""
        d = (features - self.mean).astype(np.float32)
        return ((d @ self._precision32) * d).sum(1, dtype=np.float64)  # BLAS, not einsum.

    def score(self, model, inputs):
        """(N,) distances of a batch of observations in units of the threshold; a
        non-finite observation scores inf."""
        finite = np.isfinite(inputs).reshape(len(inputs), -1).all(1)
        out = np.full(len(inputs), np.inf)
        if finite.any():
            out[finite] = self.score_features(first_layer(model, inputs[finite]))
        return out

    def score_features(self, features):
        """(N,) distances of first-layer activations (N, F) in units of the threshold."""
        return self.distance(features) / self.threshold

    def ood_probability(self, scores):
        """P(out of distribution | score), by Bayes' rule between the fitted Gaussian (log
        density -D^2 / 2) and a flat density, the two equally likely at the threshold:
        sigmoid(threshold x (score - 1) / 2). About 0 at the clean median, 1/2 at the
        threshold, 1 for a non-finite observation (score inf)."""
        z = np.clip(self.threshold * (1.0 - np.asarray(scores, dtype=float)) / 2.0, -700, 700)
        return 1.0 / (1.0 + np.exp(z))

    def ood_variance(self, scores):
        """The variance the learner adds to its epistemic part for observations of these
        ``scores``: PRIOR_VARIANCE x ood_probability."""
        return PRIOR_VARIANCE * self.ood_probability(scores)

    def save(self, directory):
        path = Path(directory) / DENSITY
        tmp = path.with_suffix(".tmp.npz")
        np.savez(tmp, mean=self.mean, precision=self.precision.astype(np.float32),
                 threshold=self.threshold, quantile=FAIL_SAFE_QUANTILE)
        tmp.replace(path)

    @classmethod
    def load(cls, directory):
        """The stored density of a learner directory; None if it has none."""
        path = Path(directory) / DENSITY
        if not path.exists():
            return None
        try:
            with np.load(path) as f:
                return cls(f["mean"], f["precision"], f["threshold"])
        except (OSError, KeyError, ValueError, zipfile.BadZipFile) as e:
            raise CheckpointError(f"{path} is unreadable ({e}): rerun `ebnn-drake calibrate "
                                  f"--models {Path(directory).parent} --data DATASET`") from e
