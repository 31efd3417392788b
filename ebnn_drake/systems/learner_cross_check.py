"""LearnerCrossCheck: flags a learner whose mean disagrees with the agreeing others."""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem, ValueProducer

from ebnn_drake.dynamics import NUM_CONTROLS
from ebnn_drake.systems.min_variance_selector import SelectorConfig, ranking, trusted


class LearnerCrossCheck(LeafSystem):
    """A check of each learner against the others, between the sensor flags and the selector.

    .. pydrake_system::

        name: LearnerCrossCheck
        input_ports:
        - <name>_control
        - <name>_variance
        - <name>_suspect (optional)
        - ...
        output_ports:
        - <name>_suspect
        - <name>_disagreement
        - ...

    The learners' (``<name>_control``, ``<name>_variance``) as the selector receives them, and
    each learner's flags before this check (``<name>_suspect``, above 0.5 = suspect;
    unconnected = not suspect). Learners i and j *disagree* by
    ``|u_i - u_j| / sqrt(v_i + v_j)``: their means' distance in the standard deviations of
    that difference, on the parts the selector ranks by (``SelectorConfig.rank_by``; "sum":
    the larger of the two). The others of learner i that could drive (``trusted``: finite,
    not suspect, below their fail-safe threshold) *agree* when there are at least two and
    every pair of them disagrees by no more than ``cross_check_sigmas``.
    ``<name>_disagreement`` is then learner i's smallest disagreement with them, else 0;
    ``<name>_suspect`` is 1.0 where that is above ``cross_check_sigmas`` or the learner's
    flags were up, else 0.0. A lone learner is never flagged against one other: of two that
    disagree, nothing says which is wrong. No fault enters the rule, and no learner learns it:
    it is a separate, ablated component (docs/design.md §6).

    Direct feedthrough of the learners' held outputs; no state.
    """

    def __init__(self, names, config=None, thresholds=None):
        super().__init__()
        self.names = tuple(names)
        self.config = config or SelectorConfig()
        self._thresholds = (np.full(len(self.names), np.inf) if thresholds is None
                            else np.asarray(thresholds, float))
        self._inputs = [(self.DeclareVectorInputPort(f"{n}_control", NUM_CONTROLS),
                         self.DeclareVectorInputPort(f"{n}_variance", NUM_CONTROLS),
                         self.DeclareVectorInputPort(f"{n}_suspect", 1)) for n in self.names]
        # (flags, disagreements), once per change of the inputs.
        self._result = self.DeclareCacheEntry(
            "check", ValueProducer(allocate=AbstractValue.Make(None).Clone,
                                   calc=lambda c, value: value.set_value(self._check(c))),
            {self.all_input_ports_ticket()})
        for i, name in enumerate(self.names):
            for part, port in enumerate(("suspect", "disagreement")):
                self.DeclareVectorOutputPort(
                    f"{name}_{port}", 1, lambda c, out, i=i, part=part: out.SetAtIndex(
                        0, self._result.Eval(c)[part][i]))

    def _check(self, context):
        u = np.array([c.Eval(context) for c, _, _ in self._inputs])
        var = np.array([v.Eval(context) for _, v, _ in self._inputs])
        flagged = np.array([s.HasValue(context) and s.Eval(context)[0] > 0.5
                            for _, _, s in self._inputs])
        score = disagreement(u, var, flagged, self.config, self._thresholds)
        return (flagged | (score > self.config.cross_check_sigmas)).astype(float), score


def pairwise(u, variance, rank_by):
    """(learners, learners): how far apart each pair's means are in the standard deviations of
    their difference, on the ranked parts."""
    gaps = np.abs(u[:, None] - u[None]) / np.sqrt(variance[:, None] + variance[None])
    return ranking(gaps, rank_by) if rank_by != "sum" else gaps.max(axis=-1)


def disagreement(u, variance, flagged, config, thresholds):
    """Each learner's disagreement with the others that could drive where they agree, else 0
    (see LearnerCrossCheck); ``flagged`` (learners,) the flags before this check."""
    could = trusted(u, np.where(flagged[:, None], np.inf, variance), config, thresholds)
    with np.errstate(invalid="ignore", divide="ignore"):
        gaps = pairwise(u, variance, config.rank_by)
    score = np.zeros(len(u))
    for i in range(len(u)):
        others = np.flatnonzero(could & (np.arange(len(u)) != i))
        inner = gaps[np.ix_(others, others)]
        if len(others) >= 2 and np.all(inner <= config.cross_check_sigmas):
            score[i] = np.nan_to_num(gaps[i, others].min(), nan=np.inf)
    return score
