"""ActionPerturbation: noise on the executed action, for recovery (DART-style) data."""

import numpy as np
from pydrake.systems.framework import LeafSystem

from ebnn_drake.config import TICK_S
from ebnn_drake.dynamics import NUM_CONTROLS
from ebnn_drake.faults import STREAMS, tick_rng


class ActionPerturbation(LeafSystem):
    """Adds slowly varying noise to a controller's action before it reaches the plant.

    .. pydrake_system::

        name: ActionPerturbation
        input_ports:
        - control
        output_ports:
        - perturbed

    The noise is an Ornstein-Uhlenbeck process per control (stationary std ``std`` =
    [steer, throttle], correlation time ``correlation_s``), drawn at each 20 Hz tick and held
    as discrete state, so that the car drifts off the expert's line and the expert's labels
    show how to come back (DART, Laskey et al. 2017). ``perturbed`` = clip(control + noise).
    With std = 0 it passes the control through unchanged.
    """

    def __init__(self, std=(0.0, 0.0), correlation_s=0.5, seed=0):
        super().__init__()
        self._std = np.asarray(std, dtype=float)
        self._decay = float(np.exp(-TICK_S / correlation_s))
        self._seed = seed
        self._control = self.DeclareVectorInputPort("control", NUM_CONTROLS)
        self._noise = self.DeclareDiscreteState(NUM_CONTROLS)
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._step_noise)
        self.DeclareVectorOutputPort("perturbed", NUM_CONTROLS, self._calc)

    def _step_noise(self, context, discrete_state):
        noise = context.get_discrete_state(self._noise).get_value()
        rng = tick_rng(self._seed, STREAMS["action_perturbation"], context.get_time())
        innovation = rng.standard_normal(NUM_CONTROLS)
        discrete_state.set_value(self._noise, self._decay * noise
                                 + np.sqrt(1 - self._decay ** 2) * self._std * innovation)

    def _calc(self, context, output):
        noise = context.get_discrete_state(self._noise).get_value()
        output.SetFromVector(np.clip(self._control.Eval(context) + noise, -1.0, 1.0))
