"""GpsInnovationMonitor: flags a GPS fix that does not follow from the recent ones."""

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ebnn_drake.config import TICK_S, MonitorConfig
from ebnn_drake.dynamics import NUM_STATES

# A history row: the fix, then the dead-reckoned displacement (x, y) accumulated up to it.
ROW = NUM_STATES + 2


def world_velocity(fix):
    """The (x, y) velocity of a fix from its body-frame velocity and yaw."""
    _, _, yaw, _, vx, vy = fix[:6]
    return np.array([vx * np.cos(yaw) - vy * np.sin(yaw), vx * np.sin(yaw) + vy * np.cos(yaw)])


def innovations_m(fix, history):
    """(the distances (m) of ``fix``'s position from where each finite row of ``history``
    (oldest first, the last a tick ago) predicts it by dead reckoning, the new row). Between
    consecutive fixes the displacement is the trapezoid rule on their velocities, so the
    prediction error does not grow with the lag (docs/design.md §6)."""
    kept = history[np.isfinite(history[:, 0])]
    if not len(kept):
        return np.zeros(0), np.r_[fix, 0.0, 0.0]
    last = kept[-1]
    reckoned = last[NUM_STATES:] + 0.5 * TICK_S * (world_velocity(last) + world_velocity(fix))
    predicted = kept[:, :2] + (reckoned - kept[:, NUM_STATES:])
    return np.hypot(*(fix[:2] - predicted).T), np.r_[fix, reckoned]


class GpsInnovationMonitor(LeafSystem):
    """A check of the GPS stream against its own motion, beside the GPS learner.

    .. pydrake_system::

        name: GpsInnovationMonitor
        input_ports:
        - gps
        output_ports:
        - suspect

    At each 20 Hz tick the fix read on ``gps`` is compared with the position that each fix
    of the last ``gps_window_s`` predicts for it by dead reckoning (moved by the fixes' own
    velocities and yaws since). ``suspect`` (held, like the learners' outputs) is 1.0 when
    any of those distances exceeds ``gps_max_innovation_m`` or the fix is not finite, else
    0.0; with no earlier finite fix (the first tick, or after a lost one) it is 0.0. A stale
    fix of a moving car (it does not move), a jump and large noise are suspect from their
    first material tick; a drift once its bias has grown by the limit within the window;
    and a fix after any of these until the corrupted ones have left the window. It knows no
    fault type: only how clean fixes relate to each other.
    """

    def __init__(self, config=None):
        super().__init__()
        config = config or MonitorConfig()
        self._limit = config.gps_max_innovation_m
        self._rows = max(1, round(config.gps_window_s / TICK_S))
        self._gps = self.DeclareVectorInputPort("gps", NUM_STATES)
        # [history (rows x ROW, oldest first; NaN: none), suspect].
        self._state = self.DeclareDiscreteState(np.r_[np.full(self._rows * ROW, np.nan), 0.0])
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._update)
        self.DeclareVectorOutputPort("suspect", BasicVector(1), self._calc_suspect,
                                     {self.discrete_state_ticket(self._state)})

    def _update(self, context, discrete_state):
        fix = np.asarray(self._gps.Eval(context), dtype=float)
        history = context.get_discrete_state(self._state).get_value()[:-1].reshape(
            self._rows, ROW)
        if not np.all(np.isfinite(fix)):  # Lost: suspect, and dead reckoning starts over.
            suspect, history = True, np.full_like(history, np.nan)
        else:
            distances, row = innovations_m(fix, history)
            suspect = bool(np.any(distances > self._limit))
            history = np.vstack([history[1:], row])
        discrete_state.set_value(self._state, np.r_[history.ravel(), float(suspect)])

    def _calc_suspect(self, context, output):
        output.SetAtIndex(0, context.get_discrete_state(self._state).get_value()[-1])
