"""BnnPolicy: one Bayesian learner driving from one sensor, with MC-dropout uncertainty."""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem

from ebnn_drake.config import DEFAULT_INFERENCE, TICK_S
from ebnn_drake.dynamics import NUM_CONTROLS
from ebnn_drake.learning.inference import DEFAULT_N_MC, mc_predictor
from ebnn_drake.learning.models import GpsNet

OUTPUTS = ("control", "variance", "epistemic", "aleatoric")
DENSITY_OUTPUTS = ("density", "out_of_distribution")


class BnnPolicy(LeafSystem):
    """Runs a trained learner (GpsNet or CameraNet) on its observation every 20 Hz tick.

    .. pydrake_system::

        name: BnnPolicy
        input_ports:
        - observation
        output_ports:
        - control
        - variance
        - epistemic
        - aleatoric
        - density (with a density)
        - out_of_distribution (with a density)

    ``observation`` is the GPS 7-vector (GpsNet) or the camera's (64, 128, 3) uint8 image
    (CameraNet); for a learner with temporal context (``model.readings`` > 1) its sensor's
    last readings stacked, as a ReadingHistory outputs them; for a GpsNet that reads the
    track, the fix followed by the track's map (models.MAP_SIZE). Each tick the observation is
    repeated ``n_mc`` times in one batch and passed
    once through the network with fresh dropout masks per copy (ebnn_drake.learning.inference.
    mc_predictor, in ``runtime`` "onnx" (ONNX Runtime, its noise seeded by ``seed``) or
    "torch"): ``control`` is the mean control (paper eq. 4), ``variance`` = ``epistemic`` +
    ``aleatoric`` per output (eq. 3). The outputs are held as discrete state (zero-order hold),
    computed from the observation read at t_k, like the expert's.

    With ``density`` (the learner's learning.density.FeatureDensity) it also outputs the
    observation's ``density`` score (1-vector, in units of its threshold) and
    ``out_of_distribution`` (1.0 where that score is above 1, else 0.0); and with
    ``density_variance`` its ``epistemic`` (so its ``variance``) gains the density's
    ``ood_variance`` on both outputs: the MC-dropout moments alone do not rise far on a
    corrupted frame (docs/design.md §10).

    A non-finite observation (e.g. GPS dropout) gives control = NaN and variance = inf (and
    density = inf, out of distribution): the selector never picks it. A wrong image shape
    raises ValueError naming the shapes.
    """

    def __init__(self, model, n_mc=DEFAULT_N_MC, runtime=DEFAULT_INFERENCE, seed=0,
                 density=None, density_variance=True):
        super().__init__()
        self.model, self.n_mc, self.runtime, self.density = model, int(n_mc), runtime, density
        self.density_variance = density_variance and density is not None
        self._mc_predict = mc_predictor(model, self.n_mc, runtime, seed,
                                        features=density is not None)
        self.is_gps = isinstance(model, GpsNet)
        self._shape = tuple(model.input_shape)
        if self.is_gps:
            self._observation = self.DeclareVectorInputPort("observation", self._shape[0])
        else:
            self._observation = self.DeclareAbstractInputPort(
                "observation", AbstractValue.Make(np.zeros(self._shape, np.uint8)))
        self._held = {name: self.DeclareDiscreteState(NUM_CONTROLS) for name in OUTPUTS}
        if density is not None:
            self._held.update({name: self.DeclareDiscreteState(1) for name in DENSITY_OUTPUTS})
        for name, index in self._held.items():
            self.DeclareStateOutputPort(name, index)
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._update)

    def predict(self, observation):
        """{output name: (2,) array} for one observation."""
        x = np.asarray(observation)
        if x.shape != self._shape:
            layout = (" (the fix, then the oval's map: track.track_map)"
                      if self.model.track_input else "")
            raise ValueError(f"{self.get_name() or type(self.model).__name__}: observation of "
                             f"shape {x.shape}, expected {self._shape}{layout}")
        if self.is_gps:
            x = x.astype(np.float32)
        if not np.all(np.isfinite(x)):
            nan, inf = np.full(NUM_CONTROLS, np.nan), np.full(NUM_CONTROLS, np.inf)
            out = {"control": nan, "variance": inf, "epistemic": inf, "aleatoric": inf}
            return {**out, **self._density_outputs(np.inf)}
        p = self._mc_predict(x)
        out = {"control": p.mean, "variance": p.variance, "epistemic": p.epistemic,
               "aleatoric": p.aleatoric}
        if self.density is not None:
            score = self.density.score_features(p.features[None])[0]
            out.update(self._density_outputs(score))
            if self.density_variance:
                ood = self.density.ood_variance(score)
                out["epistemic"], out["variance"] = p.epistemic + ood, p.variance + ood
        return out

    def _density_outputs(self, score):
        if self.density is None:
            return {}
        return {"density": np.array([score]), "out_of_distribution": np.array([float(score > 1.0)])}

    def _update(self, context, discrete_state):
        for name, value in self.predict(self._observation.Eval(context)).items():
            discrete_state.set_value(self._held[name], value)
