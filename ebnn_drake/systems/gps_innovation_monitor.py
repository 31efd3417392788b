"""GpsInnovationMonitor: flags a GPS fix that does not follow from the recent ones."""

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ebnn_drake.config import TICK_S, MonitorConfig
from ebnn_drake.dynamics import NUM_CONTROLS, NUM_STATES, vehicle_params, vehicle_step
from ebnn_drake.systems.fail_safe_steering import SUBSTEPS  # The same dead reckoning.

# A history row: the fix, the dead-reckoned displacement (x, y) accumulated up to it, and
# whether the monitor passed it (1.0) or flagged it (0.0).
ROW = NUM_STATES + 3


def world_velocity(fix):
    """The (x, y) velocity of a fix from its body-frame velocity and yaw."""
    _, _, yaw, _, vx, vy = fix[:6]
    return np.array([vx * np.cos(yaw) - vy * np.sin(yaw), vx * np.sin(yaw) + vy * np.cos(yaw)])


def innovations_m(fix, history):
    """(the distances (m) of ``fix``'s position from where each finite row of ``history``
    (oldest first, the last a tick ago) predicts it by dead reckoning, which of those rows the
    monitor passed, the new row without its flag). Between consecutive fixes the displacement
    is the trapezoid rule on their velocities, so the prediction error does not grow with the
    lag (docs/design.md §6)."""
    kept = history[np.isfinite(history[:, 0])]
    if not len(kept):
        return np.zeros(0), np.zeros(0, bool), np.r_[fix, 0.0, 0.0]
    last = kept[-1]
    reckoned = (last[NUM_STATES:NUM_STATES + 2]
                + 0.5 * TICK_S * (world_velocity(last) + world_velocity(fix)))
    predicted = kept[:, :2] + (reckoned - kept[:, NUM_STATES:NUM_STATES + 2])
    return (np.hypot(*(fix[:2] - predicted).T), kept[:, -1] > 0.5,
            np.r_[fix, reckoned])


class GpsInnovationMonitor(LeafSystem):
    """A check of the GPS stream against its own motion and the controls applied, beside the
    GPS learner.

    .. pydrake_system::

        name: GpsInnovationMonitor
        input_ports:
        - gps
        - control
        output_ports:
        - suspect
        - speed

    ``control`` is the control applied to the car (the ensemble's, after the fail-safe
    steering). The monitor carries the last fix it passed through the controls applied since,
    with the vehicle model (dynamics.vehicle_step, the expert's model): ``speed`` is that
    state's. At each 20 Hz tick the fix read on ``gps`` is compared with

    - the position that each fix of the last ``gps_window_s`` predicts for it by dead
      reckoning (moved by the fixes' own velocities and yaws since); with the reckoning
      anchor (``gps_reckoning_max_s`` > 0; off by default, docs/design.md §6) only the fixes
      the monitor passed count, and
    - with the anchor, the carried state, for up to ``gps_reckoning_max_s`` since the last
      passed fix: the fix is flagged when it lies further from that state's
      position than ``gps_max_innovation_m`` plus ``gps_reckoning_growth_mps`` times the time
      since that fix, or its yaw differs from that state's by more than
      ``gps_max_yaw_innovation_rad`` (else a fix whose noise happened to spare the position
      would anchor a wrong heading, and the model would carry it off the car's path).

    ``suspect`` (held, like the learners' outputs) is 1.0 when a distance is too large or
    the fix is not finite, else 0.0; ``speed`` (m/s; NaN before the first passed fix) is the
    car's speed as far as the monitor can tell, which the FrameChangeMonitors use. A stale
    fix of a moving car (it does not move), a jump and large noise are suspect from their
    first material tick, a drift once its bias has grown by the limit within the window. By
    the window alone, a fix after any of these stays suspect until the corrupted ones have
    left the window; with the anchor the first fix that agrees with the car's motion again is
    passed, but a passed fix of a faulty stream (a drift still small, noise that spared a
    fix) anchors it too. Without a passed fix for longer than ``gps_reckoning_max_s`` a fix
    is compared with every fix of the window. It knows no fault type: only how clean fixes
    relate to each other and to the car's motion.
    """

    def __init__(self, config=None, vehicle_config=None):
        super().__init__()
        config = config or MonitorConfig()
        self._limit = config.gps_max_innovation_m
        self._growth = config.gps_reckoning_growth_mps
        self._max_s = config.gps_reckoning_max_s
        self._yaw_limit = config.gps_max_yaw_innovation_rad
        self._rows = max(1, round(config.gps_window_s / TICK_S))
        self._params = vehicle_params(vehicle_config)
        self._gps = self.DeclareVectorInputPort("gps", NUM_STATES)
        self._control = self.DeclareVectorInputPort("control", NUM_CONTROLS)
        # [history (rows x ROW, oldest first; NaN: none), the state carried from the last
        # passed fix (7; NaN: none), seconds since that fix, suspect].
        self._state = self.DeclareDiscreteState(
            np.r_[np.full(self._rows * ROW + NUM_STATES, np.nan), 0.0, 0.0])
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._update)
        self.DeclareVectorOutputPort("suspect", BasicVector(1), self._calc_suspect,
                                     {self.discrete_state_ticket(self._state)})
        self.DeclareVectorOutputPort("speed", BasicVector(1), self._calc_speed,
                                     {self.discrete_state_ticket(self._state)})

    def _update(self, context, discrete_state):
        fix = np.asarray(self._gps.Eval(context), dtype=float)
        value = context.get_discrete_state(self._state).get_value()
        history = value[:self._rows * ROW].reshape(self._rows, ROW)
        carried, elapsed = value[self._rows * ROW:-2], value[-2]
        if np.all(np.isfinite(carried)):  # Through the control applied over the last tick.
            control = np.asarray(self._control.Eval(context), dtype=float)
            carried = vehicle_step(carried[None], control[None], self._params, TICK_S,
                                   SUBSTEPS)[0]
            elapsed += TICK_S
        anchored = np.all(np.isfinite(carried)) and elapsed <= self._max_s
        if not np.all(np.isfinite(fix)):  # Lost: suspect, and the window starts over.
            suspect, history = True, np.full_like(history, np.nan)
        else:
            distances, passed, row = innovations_m(fix, history)
            reference = distances[passed] if anchored else distances
            suspect = bool(np.any(reference > self._limit)) or (anchored and (
                np.hypot(*(fix[:2] - carried[:2])) > self._limit + self._growth * elapsed
                or abs(np.angle(np.exp(1j * (fix[2] - carried[2])))) > self._yaw_limit))
            history = np.vstack([history[1:], np.r_[row, 0.0 if suspect else 1.0]])
        if not suspect:
            carried, elapsed = fix, 0.0
        discrete_state.set_value(self._state, np.r_[history.ravel(), carried, elapsed,
                                                    float(suspect)])

    def _calc_suspect(self, context, output):
        output.SetAtIndex(0, context.get_discrete_state(self._state).get_value()[-1])

    def _calc_speed(self, context, output):
        carried = context.get_discrete_state(self._state).get_value()[self._rows * ROW:-2]
        output.SetAtIndex(0, np.hypot(carried[4], carried[5]))
