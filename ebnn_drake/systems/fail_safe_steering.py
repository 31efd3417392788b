"""FailSafeSteering: steers the fail-safe stop along the track from an estimate of the car."""

import numpy as np
from pydrake.systems.framework import LeafSystem

from ebnn_drake.config import TICK_S
from ebnn_drake.dynamics import NUM_CONTROLS, NUM_STATES, vehicle_params, vehicle_step
from ebnn_drake.systems.min_variance_selector import FAIL_SAFE

# Stanley's path-tracking law (Hoffmann et al. 2007) on the estimated state: the track's
# curvature fed forward, the heading error and atan(gain * lateral error / speed) fed back.
LATERAL_GAIN_PER_S = 1.0
SUBSTEPS = 5  # Integration steps of the vehicle model per tick (the expert's model: 5 ms).


class FailSafeSteering(LeafSystem):
    """Passes the selector's control through, but while the fail-safe stop is engaged steers
    along the track from an estimate of the car's state instead of holding the last steering
    command.

    .. pydrake_system::

        name: FailSafeSteering
        input_ports:
        - control
        - selected
        - estimate (from_estimate)
        - gps (without from_estimate)
        - gps_trusted (without from_estimate)
        output_ports:
        - control

    ``control`` and ``selected`` are the MinVarianceSelector's. While ``selected`` is -1 the
    output brakes with the selector's throttle and steers with Stanley's law on the estimate
    (the track's curvature, the heading error, atan(gain x lateral error / speed)). Without an
    estimate (NaN) the selector's held steering passes through (a component that cannot know
    where the car is does not pretend to).

    With ``from_estimate`` (what the builder does where the monitors are on) the estimate is
    the ``estimate`` input, the GpsInnovationMonitor's (the last fix it passed, dead-reckoned
    to this tick; the state the TrackDepartureMonitor judges), and the system keeps no state.

    Without it (the monitors off) the system dead-reckons its own: ``gps`` is the GPS fix and
    ``gps_trusted`` the selector's flag that the GPS learner could drive (then its fix is taken
    as true). The state is the estimate of the car's state at the last tick and the fix read
    then: each 20 Hz update carries the previous tick's fix, if the GPS learner trusted it,
    else the previous estimate, forward through the control applied since, with the vehicle
    model (dynamics.vehicle_step, the model the MPC-DDP expert plans with). (At an update every
    input still shows the previous tick: the learners' held outputs, the selector's flag and
    control; only the fix is this tick's, which is why the state keeps the fix until the next
    tick.) Where the GPS learner is never trusted there is no estimate: on ovals it was not
    trained on, the stop then held its steering off the track (docs/results/stop_estimate).

    Braking from 5 m/s holding the steering of the moment takes the car 0.35-0.8 m outward in
    a turn, and off the track where the stop begins at a turn's entry (docs/design.md §6).
    """

    def __init__(self, track, vehicle_config=None, from_estimate=False):
        super().__init__()
        self._track = track
        self._params = vehicle_params(vehicle_config)
        self._wheelbase = self._params.lf + self._params.lr
        self._steer_gain = self._params.steer_gain
        self._control = self.DeclareVectorInputPort("control", NUM_CONTROLS)
        self._selected = self.DeclareVectorInputPort("selected", 1)
        if from_estimate:
            self._estimate = self.DeclareVectorInputPort("estimate", NUM_STATES)
        else:
            self._estimate = None
            self._gps = self.DeclareVectorInputPort("gps", NUM_STATES)
            self._trusted = self.DeclareVectorInputPort("gps_trusted", 1)
            # [the estimate of the state at the last tick (7), the fix read then (7)].
            self._state = self.DeclareDiscreteState(np.full(2 * NUM_STATES, np.nan))
            self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._dead_reckon)
        self.DeclareVectorOutputPort("control", NUM_CONTROLS,
                                     lambda c, out: out.SetFromVector(self._output(c)))

    def _output(self, context):
        control = np.array(self._control.Eval(context), dtype=float)
        if self._selected.Eval(context)[0] != FAIL_SAFE:
            return control
        estimate = (self._estimate.Eval(context) if self._estimate is not None
                    else context.get_discrete_state(self._state).get_value()[:NUM_STATES])
        if np.all(np.isfinite(estimate)):
            control[0] = np.clip(self.steering(estimate), -1.0, 1.0)
        return control

    def steering(self, state):
        """Stanley's steering command (in units of the steering input) for a state."""
        s, lateral, heading = (float(v) for v in self._track.frenet(state))
        speed = max(float(state[4]), 0.0)
        angle = (np.arctan(self._wheelbase * float(self._track.curvature(s))) - heading
                 - np.arctan(LATERAL_GAIN_PER_S * lateral / (speed + 1.0)))
        return angle / self._steer_gain

    def _dead_reckon(self, context, discrete_state):
        state = context.get_discrete_state(self._state).get_value()
        estimate, fix = state[:NUM_STATES], state[NUM_STATES:]
        start = fix if self._trusted.Eval(context)[0] > 0.5 else estimate
        if np.all(np.isfinite(start)):
            estimate = vehicle_step(start[None], self._output(context)[None], self._params,
                                    TICK_S, SUBSTEPS)[0]
        discrete_state.set_value(self._state, np.r_[estimate, self._gps.Eval(context)])
