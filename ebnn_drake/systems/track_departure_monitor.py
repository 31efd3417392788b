"""TrackDepartureMonitor: flags a car about to leave the track, whoever is driving it."""

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ebnn_drake.config import TICK_S, MonitorConfig, VehicleConfig
from ebnn_drake.dynamics import GRAVITY, NUM_STATES
from ebnn_drake.systems.min_variance_selector import SelectorConfig

LOOKAHEAD_STEP_M = 0.25  # Spacing of the curvature samples along the stopping distance.
# Moving out slower than this (m/s) is standing (the summaries' "stood still"): the fixes'
# velocity noise must not make a standing car beyond the band flicker in and out of it.
STANDING_MPS = 0.1


class TrackDepartureMonitor(LeafSystem):
    """A check of the car's estimated pose against the track: the ensemble's last line of
    defence when every learner is confidently wrong (on an oval they never saw, say).

    .. pydrake_system::

        name: TrackDepartureMonitor
        input_ports:
        - estimate
        output_ports:
        - departing
        - too_fast

    ``estimate`` is a 7-vector state of the car (the GpsInnovationMonitor's: the last fix it
    passed, dead-reckoned to this tick; NaN before the first). ``departing`` is 1.0 (else
    0.0, also for a non-finite estimate) where

    - that state, carried ``departure_horizon_s`` ahead at its lateral velocity across the
      track (body velocity turned by the heading error), lies more than
      ``departure_fraction`` of the track's half width off the centre line and (with
      ``departure_needs_outward``) the car moves further out at STANDING_MPS or more: a car
      standing beyond the band, or moving along the line or back to it, is not departing,
      or a fail-safe stop beyond the band would hold it there for good; or
    - with ``departure_grip_fraction`` > 0, the car is too fast for a turn ahead: braking
      from here with the stop's throttle (``stop_throttle``, the vehicle's brake force) it
      would reach some point of the track within its stopping distance, after a tick's
      reaction, faster than sqrt(a / curvature) there, a being that fraction of the tyres'
      peak lateral acceleration (``pacejka_d`` g). A car that enters a turn too fast cannot
      be stopped on the track once the lateral prediction sees it leave (tried on a narrower
      oval: camera nets at 8 m/s, 0.5 s before the turn).

    ``too_fast`` is 1.0 where the second check alone holds; with ``departure_grip_action``
    "brake" that check is not part of ``departing`` (the selector brakes while the learner it
    chose steers, its ``too_fast`` input).

    The ensemble's selector engages the fail-safe stop while ``departing`` is 1.0 (no
    learner's distrust) and drives on once it is 0.0 again (a car turned back towards the
    line, slow enough for the turn). It knows nothing of any learner or fault.
    """

    def __init__(self, track, config=None, vehicle_config=None, stop_throttle=None):
        super().__init__()
        config, vehicle = config or MonitorConfig(), vehicle_config or VehicleConfig()
        if stop_throttle is None:
            stop_throttle = SelectorConfig().stop_throttle
        self._track = track
        self._limit = config.departure_fraction * track.half_width
        self._horizon = config.departure_horizon_s
        self._needs_outward = config.departure_needs_outward
        self._lateral_grip = config.departure_grip_fraction * vehicle.pacejka_d * GRAVITY
        self._deceleration = vehicle.brake_force_n_per_unit * abs(stop_throttle) / vehicle.mass_kg
        self._grip_stops = config.departure_grip_action == "stop"
        self._estimate = self.DeclareVectorInputPort("estimate", NUM_STATES)
        estimate = {self.input_port_ticket(self._estimate.get_index())}
        # Cached until the estimate changes (once a tick); departing reads too_fast's.
        self.DeclareVectorOutputPort("departing", BasicVector(1), self._calc_departing, estimate)
        self._too_fast = self.DeclareVectorOutputPort("too_fast", BasicVector(1),
                                                      self._calc_too_fast, estimate)

    def predicted_lateral(self, state):
        """The lateral error (m, + = left) of ``state`` carried the horizon ahead, now, and
        the lateral velocity (m/s) across the track."""
        _, lateral, heading = (float(v) for v in self._track.frenet(state))
        across = state[4] * np.sin(heading) + state[5] * np.cos(heading)
        return lateral + self._horizon * across, lateral, across

    def leaving_band(self, state):
        """Whether the car is predicted beyond the band (and, with departure_needs_outward,
        further off than now; without a horizon, moving away from the line)."""
        predicted, lateral, across = self.predicted_lateral(state)
        outward = ((abs(predicted) - abs(lateral)) / self._horizon if self._horizon
                   else across * np.sign(lateral))
        return abs(predicted) > self._limit and not (self._needs_outward
                                                     and outward < STANDING_MPS)

    def too_fast(self, state):
        """Whether braking now, the car would reach a turn within its stopping distance
        faster than the grip allows there."""
        if self._lateral_grip <= 0 or self._deceleration <= 0:
            return False
        speed = max(float(state[4]), 0.0)
        stopping = speed ** 2 / (2.0 * self._deceleration)
        ahead = np.arange(0.0, stopping + LOOKAHEAD_STEP_M, LOOKAHEAD_STEP_M)
        s = float(self._track.frenet(state)[0])
        curvature = np.abs(self._track.curvature(s + ahead))
        braked = speed ** 2 - 2.0 * self._deceleration * np.maximum(ahead - speed * TICK_S, 0.0)
        return bool(np.any(braked * curvature > self._lateral_grip))

    def _finite_estimate(self, context):
        state = np.asarray(self._estimate.Eval(context), dtype=float)
        return state if np.all(np.isfinite(state)) else None

    def _calc_departing(self, context, output):
        state = self._finite_estimate(context)
        output.SetAtIndex(0, float(state is not None and (self.leaving_band(state) or (
            self._grip_stops and self._too_fast.Eval(context)[0] > 0.5))))

    def _calc_too_fast(self, context, output):
        state = self._finite_estimate(context)
        output.SetAtIndex(0, float(state is not None and self.too_fast(state)))
