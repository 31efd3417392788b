"""MinVarianceSelector: chooses among redundant learners by their predictive variance."""

from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import LeafSystem

from ebnn_drake.config import TICK_S
from ebnn_drake.dynamics import NUM_CONTROLS

STRATEGIES = ("min_variance", "inverse_variance", "hysteresis")
FAIL_SAFE = -1  # The `selected` value while the fail-safe stop is engaged.


def drivers(names):
    """The (``selected`` value, name) of everything that can drive: each learner of ``names``
    by its index, then the fail-safe stop."""
    return [*enumerate(names), (FAIL_SAFE, "fail_safe")]


@dataclass
class SelectorConfig:
    """How the ensemble's control is chosen (docs/design.md §6)."""

    strategy: str = "min_variance"
    # Which variance ranks the learners: "steer" (the paper), "throttle" or "sum".
    rank_by: str = "steer"
    # hysteresis: switch when a learner's variance is below (1 - margin) x the current one's,
    # or when it has been lower for dwell_s seconds in a row.
    margin: float = 0.3
    dwell_s: float = 0.25
    # Fail-safe: every learner's ranking variance above this (or non-finite) => stop.
    fail_safe_variance: float = float("inf")
    stop_throttle: float = -0.5

    def validate(self):
        if self.strategy not in STRATEGIES:
            raise ValueError(f"unknown selector {self.strategy!r}; choose from {STRATEGIES}")
        if self.rank_by not in ("steer", "throttle", "sum"):
            raise ValueError(f"rank_by must be steer, throttle or sum, got {self.rank_by!r}")
        return self


class MinVarianceSelector(LeafSystem):
    """Drives with the learner of least predictive variance (Lee et al. 2019, Alg. 1 step 5).

    .. pydrake_system::

        name: MinVarianceSelector
        input_ports:
        - <name>_control
        - <name>_variance
        - ...
        output_ports:
        - control
        - selected

    One (``<name>_control``, ``<name>_variance``) pair of 2-vectors per learner, in ``names`` order.
    ``selected`` is the index of the learner driving (for ``inverse_variance``, the one of
    largest weight), or -1 while the fail-safe stop is engaged (every learner's variance above
    ``fail_safe_variance`` or non-finite): then steer is held at 0 and the throttle brakes.
    A learner whose mean or variance is NaN/inf is never selected; ties go to the lower index.

    ``control`` and ``selected`` are direct feedthrough of the learners' held outputs (no
    extra tick of latency). The discrete state, updated at 20 Hz, remembers the previous
    tick's choice and for how long a challenger has been better (for ``hysteresis``).
    """

    def __init__(self, names, config=None):
        super().__init__()
        self.names = tuple(names)
        self.config = (config or SelectorConfig()).validate()
        self._inputs = [(self.DeclareVectorInputPort(f"{n}_control", NUM_CONTROLS),
                         self.DeclareVectorInputPort(f"{n}_variance", NUM_CONTROLS))
                        for n in self.names]
        self._memory = self.DeclareDiscreteState(INITIAL_MEMORY)
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._remember)
        self.DeclareVectorOutputPort("control", NUM_CONTROLS,
                                     lambda c, out: out.SetFromVector(self._decide(c)[0]))
        self.DeclareVectorOutputPort("selected", 1,
                                     lambda c, out: out.SetAtIndex(0, self._decide(c)[1]))

    def _read(self, context):
        u = np.array([p.Eval(context) for p, _ in self._inputs])
        var = np.array([p.Eval(context) for _, p in self._inputs])
        return u, var

    def _decide(self, context):
        """(control, selected, new memory) for the learners' current outputs."""
        memory = context.get_discrete_state(self._memory).get_value()
        return select(*self._read(context), memory, self.config)

    def _remember(self, context, discrete_state):
        discrete_state.set_value(self._memory, self._decide(context)[2])


# The selector's memory: [previous selection, challenger index, seconds the challenger has been
# better]; at the start, learner 0 and no challenger.
INITIAL_MEMORY = np.array([0.0, -1.0, 0.0])


def ranking(variance, rank_by):
    """The variance the learners are ranked by, from variances of shape (..., 2)."""
    return {"steer": variance[..., 0], "throttle": variance[..., 1],
            "sum": variance.sum(axis=-1)}[rank_by]


def select(u, variance, memory, config):
    """The selection rule on arrays u, variance (learners, 2); see MinVarianceSelector."""
    c = config
    rank = ranking(variance, c.rank_by)
    valid = np.isfinite(u).all(axis=1) & np.isfinite(variance).all(axis=1) & (rank >= 0)
    rank = np.where(valid, rank, np.inf)
    previous = int(memory[0])
    if not np.any(rank <= c.fail_safe_variance):
        return np.array([0.0, c.stop_throttle]), FAIL_SAFE, np.array([FAIL_SAFE, -1.0, 0.0])
    best = int(np.argmin(rank))  # argmin takes the first of equal values: ties -> lower index.
    if c.strategy == "inverse_variance":
        weights = np.where(valid[:, None], 1.0 / np.maximum(variance, 1e-12), 0.0)
        control = (weights * np.where(valid[:, None], u, 0.0)).sum(0) / weights.sum(0)
        return control, best, np.array([best, -1.0, 0.0])
    chosen, challenger, better_for = best, -1, 0.0
    if (c.strategy == "hysteresis" and best != previous and 0 <= previous < len(rank)
            and np.isfinite(rank[previous])):
        better_for = memory[2] + TICK_S if best == int(memory[1]) else TICK_S
        if not (rank[best] < (1.0 - c.margin) * rank[previous] or better_for >= c.dwell_s - 1e-9):
            chosen, challenger = previous, best
        else:
            better_for = 0.0
    return u[chosen].copy(), chosen, np.array([chosen, challenger, better_for])
