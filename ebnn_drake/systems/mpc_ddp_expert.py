"""MpcDdpExpert: the receding-horizon DDP driver whose controls are the imitation labels."""

import time

import numpy as np
from pydrake.systems.framework import LeafSystem

from ebnn_drake.config import TICK_S, Config
from ebnn_drake.ddp import DdpSolver
from ebnn_drake.dynamics import NUM_CONTROLS, NUM_STATES
from ebnn_drake.track import OvalTrack


class MpcDdpExpert(LeafSystem):
    """Solves the DDP of ebnn_drake.ddp from the clean state every tick and holds u0.

    .. pydrake_system::

        name: MpcDdpExpert
        input_ports:
        - state
        output_ports:
        - control

    ``state`` is the clean 7-vector; ``control`` is [steer, throttle] in [-1, 1].

    Timing (the project's convention): a periodic discrete update every ``TICK_S`` (20 Hz,
    offset 0) reads ``state`` at t_k and sets the held ``control`` for [t_k, t_k+1): zero ticks
    of sensing-to-actuation latency, as for the learners. ``control`` is a state output port
    (zero-order hold, no direct feedthrough), so it is [0, 0] until the first update at t = 0.

    The warm start (the last plan) is discrete state too, so each context owns its own solver
    history and a fresh context starts cold. ``solve_times_ms`` collects the wall time of every
    solve (for benchmarks); ``solver`` is the DdpSolver (its ``plan`` is the latest solution).
    """

    def __init__(self, config=None, track=None):
        super().__init__()
        config = config or Config()
        self.solver = DdpSolver(config, track or OvalTrack(config.track))
        self.solve_times_ms = []
        self._state = self.DeclareVectorInputPort("state", NUM_STATES)
        self._control = self.DeclareDiscreteState(np.zeros(NUM_CONTROLS))
        self._plan_index = self.DeclareDiscreteState(np.zeros(self.solver.plan_vector_size()))
        self.DeclareStateOutputPort("control", self._control)
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._update)

    def _update(self, context, discrete_state):
        x = self._state.Eval(context)
        self.solver.plan_from_vector(context.get_discrete_state(self._plan_index).value())
        start = time.perf_counter()
        u = self.solver.solve(x)
        self.solve_times_ms.append(1e3 * (time.perf_counter() - start))
        discrete_state.set_value(self._control, u)
        discrete_state.set_value(self._plan_index, self.solver.plan_to_vector())

