"""MinVarianceSelector: chooses among redundant learners by their predictive variance."""

from dataclasses import dataclass, field

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem, ValueProducer

from ebnn_drake.config import GRIP_ACTIONS, TICK_S, MonitorConfig
from ebnn_drake.dynamics import NUM_CONTROLS

STRATEGIES = ("min_variance", "inverse_variance", "hysteresis")
FAIL_SAFE_MODES = ("calibrated", "fixed", "off")
STOP_STEERING = ("track", "hold")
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
    # Fail-safe stop: when every learner's ranking variance is above its threshold (or is
    # non-finite), brake with stop_throttle, holding the last steering command. Thresholds:
    # "calibrated", each learner's own (learning/calibration.py, stored with its weights);
    # "fixed", fail_safe_variance for every learner; "off", none (it still stops when no
    # learner has a finite output: there is nothing to drive with).
    fail_safe: str = "calibrated"
    fail_safe_variance: float = float("inf")
    stop_throttle: float = -0.5
    # The fail-safe stop holds until a learner trusted on this tick has been trusted on most
    # recent ticks: its share of them, an exponential average over fail_safe_trust_s, at
    # least TRUST_TO_DRIVE. Under intermittent faults each learner was trusted for a tick or
    # two at a time, and each took the braking car and gave it full throttle (all three at
    # p = 0.5 left the track, docs/results/fault_matrix_unseen); a clean learner above its
    # threshold for one tick keeps its share and drives on at once. 0: it drives on at the
    # first trusted tick (the rule before).
    fail_safe_trust_s: float = 0.5
    # The TrackDepartureMonitor's flag (the ``departing`` input) stops the car but is no
    # learner's distrust: the shares above count the learners' own flags, so a stop for a
    # turn taken too fast ends as soon as the flag does. True: it is added to every learner's
    # flags, and after each such stop the learners' shares had to rebuild (0.9 s): on
    # fault_matrix_unseen3's tight turns the camera nets, alone, braked to a standstill
    # before each turn they took too fast (the rule before).
    departure_counts_as_distrust: bool = False
    # How the fail-safe stop steers: "track", along the track (FailSafeSteering, after the
    # selector) from the GPS monitor's estimate where the monitors are on (the last fix it
    # passed, dead-reckoned; since docs/results/stop_estimate), else from a state it
    # dead-reckons itself from the last fix the GPS learner was trusted on (the rule before,
    # and none where the GPS learner was never trusted); "hold", the last steering command
    # (the selector alone).
    stop_steering: str = "track"
    # The sensor-stream monitors: a learner whose sensor they flag is passed over.
    monitors: MonitorConfig = field(default_factory=MonitorConfig)
    # The feature-density gate: a learner whose observation is out of its training
    # distribution (BnnPolicy's out_of_distribution, learning/density.py) is passed over.
    # On by default, with the monitors: measured in docs/results/fault_matrix_gate.
    density_gate: bool = True
    # Whether the gate also passes over the GPS learner while the GPS monitor is on (false:
    # the monitor's flag alone judges a GPS fix). False saved a restart from the fail-safe
    # stop (docs/results/restart_gps_gate) and lost a clean drive on a narrower oval, where
    # the GPS net drove far out of its distribution (docs/results/other_tracks): not adopted.
    density_gate_gps: bool = True
    # The cross-check between learners (LearnerCrossCheck): a learner whose mean is more than
    # this many standard deviations of the difference from each of the others, where those
    # agree, is passed over. 0: none (the default; measured in docs/results/cross_check).
    cross_check_sigmas: float = 0.0

    @property
    def flags(self):
        """Whether the selector has ``<name>_suspect`` inputs (monitors, density gate or
        cross-check)."""
        return self.monitors.enabled or self.density_gate or self.cross_check_sigmas > 0

    def validate(self):
        if self.strategy not in STRATEGIES:
            raise ValueError(f"unknown selector {self.strategy!r}; choose from {STRATEGIES}")
        if self.rank_by not in ("steer", "throttle", "sum"):
            raise ValueError(f"rank_by must be steer, throttle or sum, got {self.rank_by!r}")
        if self.stop_steering not in STOP_STEERING:
            raise ValueError(f"stop_steering must be one of {STOP_STEERING}, got "
                             f"{self.stop_steering!r}")
        if not self.cross_check_sigmas >= 0:
            raise ValueError(f"cross_check_sigmas must be >= 0 (0: no cross-check), got "
                             f"{self.cross_check_sigmas!r}")
        if self.monitors.departure_grip_action not in GRIP_ACTIONS:
            raise ValueError(f"monitors.departure_grip_action must be one of {GRIP_ACTIONS}, "
                             f"got {self.monitors.departure_grip_action!r}")
        if self.fail_safe not in FAIL_SAFE_MODES:
            raise ValueError(f"fail_safe must be one of {FAIL_SAFE_MODES}, got "
                             f"{self.fail_safe!r}")
        return self

    def thresholds(self, names, calibrated=None):
        """The fail-safe threshold of each learner of ``names`` (an array), ``calibrated``
        being {learner: its calibrated threshold}."""
        if self.fail_safe == "calibrated":
            missing = [n for n in names if n not in (calibrated or {})]
            if missing:
                raise ValueError(f"fail_safe 'calibrated' needs the calibrated thresholds of "
                                 f"{missing} (see learning/calibration.py), or use 'fixed' "
                                 "or 'off'")
            return np.array([calibrated[n] for n in names], dtype=float)
        value = self.fail_safe_variance if self.fail_safe == "fixed" else np.inf
        return np.full(len(names), value)


class MinVarianceSelector(LeafSystem):
    """Drives with the learner of least predictive variance (Lee et al. 2019, Alg. 1 step 5).

    .. pydrake_system::

        name: MinVarianceSelector
        input_ports:
        - <name>_control
        - <name>_variance
        - <name>_suspect (with monitors or the density gate)
        - ...
        - departing (optional)
        - too_fast (optional)
        output_ports:
        - control
        - selected
        - <name>_trusted
        - ...

    One (``<name>_control``, ``<name>_variance``) pair of 2-vectors per learner, in ``names`` order.
    ``selected`` is the index of the learner driving (for ``inverse_variance``, the one of
    largest weight), or -1 while the fail-safe stop is engaged: every learner's variance is
    above its threshold (``SelectorConfig.thresholds``; ``calibrated`` is {learner: its
    calibrated threshold}) or non-finite. Then the throttle brakes and the steering holds the
    last command a learner gave, so that a car stopping in a turn stays on its arc; the
    ensemble drives on once a learner is back below its threshold and has been below it on
    most recent ticks (``fail_safe_trust_s``). A learner whose mean
    or variance is NaN/inf is never selected; ties go to the lower index. With
    ``monitors.enabled`` or ``density_gate`` each learner also has a ``<name>_suspect`` input
    (the sum of its sensor monitor's flag and its out_of_distribution flag; above 0.5 =
    suspect): a suspect learner is passed over as if its variance were inf. While
    ``departing`` (the TrackDepartureMonitor's flag, where connected) is above 0.5 the
    fail-safe stop is engaged whatever the learners show; it is not a learner's flag
    (``departure_counts_as_distrust``). While ``too_fast`` (its other flag, where connected:
    ``departure_grip_action`` "brake") is above 0.5 the learner chosen steers and the throttle
    is at most ``stop_throttle``.

    ``<name>_trusted`` is 1.0 on the ticks where that learner could drive by its own
    flags (finite, below its threshold, not suspect), else 0.0 (FailSafeSteering trusts the
    GPS fix by it).

    ``control``, ``selected`` and the flags are direct feedthrough of the learners' held
    outputs (no extra tick of latency). The discrete state, updated at 20 Hz, remembers the previous
    tick's choice, for how long a challenger has been better (for ``hysteresis``) and the
    last steering command.
    """

    def __init__(self, names, config=None, calibrated=None):
        super().__init__()
        self.names = tuple(names)
        self.config = (config or SelectorConfig()).validate()
        self.fail_safe_thresholds = self.config.thresholds(self.names, calibrated)
        self._inputs = [(self.DeclareVectorInputPort(f"{n}_control", NUM_CONTROLS),
                         self.DeclareVectorInputPort(f"{n}_variance", NUM_CONTROLS))
                        for n in self.names]
        self._suspects = [self.DeclareVectorInputPort(f"{n}_suspect", 1) for n in self.names
                          ] if self.config.flags else []
        self._departing = self.DeclareVectorInputPort("departing", 1)
        self._too_fast = self.DeclareVectorInputPort("too_fast", 1)
        self._memory = self.DeclareDiscreteState(initial_memory(len(self.names)))
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._remember)
        # (control, selected, new memory, trusted), once per change of the inputs or memory.
        self._decision = self.DeclareCacheEntry(
            "decision", ValueProducer(allocate=AbstractValue.Make(None).Clone,
                                      calc=lambda c, value: value.set_value(self._decide(c))),
            {self.all_input_ports_ticket(), self.discrete_state_ticket(self._memory)})
        self.DeclareVectorOutputPort(
            "control", NUM_CONTROLS,
            lambda c, out: out.SetFromVector(self._decision.Eval(c)[0]))
        self.DeclareVectorOutputPort(
            "selected", 1, lambda c, out: out.SetAtIndex(0, self._decision.Eval(c)[1]))
        for i, name in enumerate(self.names):
            self.DeclareVectorOutputPort(
                f"{name}_trusted", 1,
                lambda c, out, i=i: out.SetAtIndex(0, float(self._decision.Eval(c)[3][i])))

    def _decide(self, context):
        """(control, selected, new memory, trusted) for the learners' current outputs."""
        u = np.array([p.Eval(context) for p, _ in self._inputs])
        var = np.array([p.Eval(context) for _, p in self._inputs])
        suspect = np.array([p.Eval(context)[0] > 0.5 for p in self._suspects], dtype=bool)
        if suspect.size:
            var = np.where(suspect[:, None], np.inf, var)
        memory = context.get_discrete_state(self._memory).get_value()
        departing, too_fast = (port.HasValue(context) and port.Eval(context)[0] > 0.5
                               for port in (self._departing, self._too_fast))
        return select(u, var, memory, self.config, self.fail_safe_thresholds, departing,
                      too_fast)

    def _remember(self, context, discrete_state):
        discrete_state.set_value(self._memory, self._decision.Eval(context)[2])


TRUST_TO_DRIVE = 0.9  # See SelectorConfig.fail_safe_trust_s.


def initial_memory(learners):
    """The selector's memory: [previous selection, challenger index, seconds the challenger
    has been better, last steering command, each learner's trust (fail_safe_trust_s)]; at the
    start, learner 0, no challenger, straight ahead, every learner trusted."""
    return np.r_[0.0, -1.0, 0.0, 0.0, np.ones(learners)]


def ranking(variance, rank_by):
    """The variance the learners are ranked by, from variances of shape (..., 2)."""
    return {"steer": variance[..., 0], "throttle": variance[..., 1],
            "sum": variance.sum(axis=-1)}[rank_by]


def _valid_ranking(u, variance, rank_by):
    """(the ranking variance, inf where a learner's output is not finite; that validity)."""
    rank = ranking(variance, rank_by)
    valid = np.isfinite(u).all(axis=1) & np.isfinite(variance).all(axis=1) & (rank >= 0)
    return np.where(valid, rank, np.inf), valid


def _within(rank, thresholds):
    return np.isfinite(rank) & (rank <= thresholds)


def trusted(u, variance, config, thresholds):
    """Which learners could drive: valid outputs and ranking variance within the threshold."""
    return _within(_valid_ranking(u, variance, config.rank_by)[0], thresholds)


def select(u, variance, memory, config, thresholds, departing=False, too_fast=False):
    """The selection rule on arrays u, variance (learners, 2) and the learners' fail-safe
    ``thresholds``, with the car ``departing`` or not and ``too_fast`` for a turn or not;
    returns (control, selected, new memory, which learners are trusted: the ``trusted`` of
    these arrays). See MinVarianceSelector."""
    control, selected, memory, within = _select(u, variance, memory, config, thresholds,
                                                departing)
    if too_fast and selected != FAIL_SAFE:
        control[1] = min(control[1], config.stop_throttle)
    return control, selected, memory, within


def _select(u, variance, memory, config, thresholds, departing):
    c = config
    rank, valid = _valid_ranking(u, variance, c.rank_by)
    previous, steer, within = int(memory[0]), memory[3], _within(rank, thresholds)
    trust = memory[4:]
    if c.fail_safe_trust_s > 0:
        trust = trust + min(1.0, TICK_S / c.fail_safe_trust_s) * (within - trust)
    if departing or not np.any(within) or (
            previous == FAIL_SAFE and not np.any(within & (trust >= TRUST_TO_DRIVE - 1e-9))):
        return (np.array([steer, c.stop_throttle]), FAIL_SAFE,
                np.r_[FAIL_SAFE, -1.0, 0.0, steer, trust], within)
    best = int(np.argmin(rank))  # argmin takes the first of equal values: ties -> lower index.
    if c.strategy == "inverse_variance":
        weights = np.where(valid[:, None], 1.0 / np.maximum(variance, 1e-12), 0.0)
        control = (weights * np.where(valid[:, None], u, 0.0)).sum(0) / weights.sum(0)
        return control, best, np.r_[best, -1.0, 0.0, control[0], trust], within
    chosen, challenger, better_for = best, -1, 0.0
    if (c.strategy == "hysteresis" and best != previous and 0 <= previous < len(rank)
            and np.isfinite(rank[previous])):
        better_for = memory[2] + TICK_S if best == int(memory[1]) else TICK_S
        if not (rank[best] < (1.0 - c.margin) * rank[previous] or better_for >= c.dwell_s - 1e-9):
            chosen, challenger = previous, best
        else:
            better_for = 0.0
    return (u[chosen].copy(), chosen, np.r_[chosen, challenger, better_for, u[chosen][0], trust],
            within)
