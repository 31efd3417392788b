"""GpsInnovationMonitor: flags a GPS fix that does not follow from the previous one."""

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ebnn_drake.config import TICK_S, MonitorConfig
from ebnn_drake.dynamics import NUM_STATES


def innovation_m(fix, previous):
    """The distance (m) of ``fix``'s position from where ``previous`` (a fix a tick earlier)
    predicts it by its body-frame velocity and yaw; NaN without a finite previous fix."""
    x, y, yaw, _, vx, vy = previous[:6]
    predicted = np.array([x, y]) + TICK_S * np.array(
        [vx * np.cos(yaw) - vy * np.sin(yaw), vx * np.sin(yaw) + vy * np.cos(yaw)])
    return float(np.hypot(*(fix[:2] - predicted)))


class GpsInnovationMonitor(LeafSystem):
    """A check of the GPS stream against its own motion, beside the GPS learner.

    .. pydrake_system::

        name: GpsInnovationMonitor
        input_ports:
        - gps
        output_ports:
        - suspect

    At each 20 Hz tick the fix read on ``gps`` is compared with the position the previous
    tick's fix predicts (its position moved one tick by its own velocity and yaw). ``suspect``
    (held, like the learners' outputs) is 1.0 when the distance exceeds
    ``gps_max_innovation_m`` or the fix is not finite, else 0.0; on the first tick, with no
    previous fix, it is 0.0. A stale fix of a moving car (it does not move), a jump and large
    noise are suspect from their first material tick; a slow drift stays inside the clean
    step-to-step spread. It knows no fault type: only how consecutive clean fixes relate.
    """

    def __init__(self, config=None):
        super().__init__()
        self._limit = (config or MonitorConfig()).gps_max_innovation_m
        self._gps = self.DeclareVectorInputPort("gps", NUM_STATES)
        # [previous fix (NaN: none yet), suspect].
        self._state = self.DeclareDiscreteState(np.r_[np.full(NUM_STATES, np.nan), 0.0])
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._update)
        self.DeclareVectorOutputPort("suspect", BasicVector(1), self._calc_suspect,
                                     {self.discrete_state_ticket(self._state)})

    def _update(self, context, discrete_state):
        fix = np.asarray(self._gps.Eval(context), dtype=float)
        previous = context.get_discrete_state(self._state).get_value()[:NUM_STATES]
        if not np.all(np.isfinite(fix)):
            suspect = True
        elif not np.all(np.isfinite(previous)):
            suspect = False
        else:
            suspect = innovation_m(fix, previous) > self._limit
        discrete_state.set_value(self._state, np.r_[fix, float(suspect)])

    def _calc_suspect(self, context, output):
        output.SetAtIndex(0, context.get_discrete_state(self._state).GetAtIndex(NUM_STATES))
