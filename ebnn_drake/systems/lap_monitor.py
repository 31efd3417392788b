"""LapMonitor: lap progress and track-relative errors; ends the run on a crash."""

from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import EventStatus, LeafSystem

from ebnn_drake.config import TICK_S
from ebnn_drake.dynamics import NUM_STATES


@dataclass
class RunOutcome:
    """How a simulation ended, filled in by LapMonitor's Simulator monitor."""

    crashed: bool = False
    crash_time_s: float | None = None
    crash_position: list | None = None
    finished: bool = False


class LapMonitor(LeafSystem):
    """Tracks the distance driven along the track and reports where the car is.

    .. pydrake_system::

        name: LapMonitor
        input_ports:
        - state
        output_ports:
        - progress
        - frenet

    ``progress`` (from discrete state, updated at 20 Hz) is the number of laps completed (a
    float: distance along the track / lap length), counted from the start pose; driving
    backwards subtracts.
    ``frenet`` (direct feedthrough) is [s, lateral error (m, + = left), heading error (rad)].
    Use :meth:`make_monitor` with ``Simulator.set_monitor``: leaving the track (|lateral error|
    > half width) ends the simulation as a crash, and reaching ``laps`` ends it as finished.
    """

    def __init__(self, track):
        super().__init__()
        self._track = track
        self._state_port = self.DeclareVectorInputPort("state", NUM_STATES)
        # [distance travelled (m), arc length s at the last update (m)]
        self._odometer = self.DeclareDiscreteState(2)
        self.DeclareInitializationDiscreteUpdateEvent(self._start)
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._advance)
        self._progress = self.DeclareVectorOutputPort(
            "progress", 1, self._calc_progress, prerequisites_of_calc={self.xd_ticket()})
        self._frenet = self.DeclareVectorOutputPort("frenet", 3, self._calc_frenet)

    def _s(self, context):
        return float(self._track.project(self._state_port.Eval(context)[:2])[0])

    def _start(self, context, discrete_state):
        discrete_state.set_value(self._odometer, [0.0, self._s(context)])

    def _advance(self, context, discrete_state):
        distance, last_s = context.get_discrete_state(self._odometer).get_value()
        s, lap = self._s(context), self._track.lap_length
        distance += np.mod(s - last_s + 0.5 * lap, lap) - 0.5 * lap
        discrete_state.set_value(self._odometer, [distance, s])

    def _calc_progress(self, context, output):
        distance = context.get_discrete_state(self._odometer).get_value()[0]
        output.SetAtIndex(0, distance / self._track.lap_length)

    def _calc_frenet(self, context, output):
        output.SetFromVector(np.array(self._track.frenet(self._state_port.Eval(context))))

    def make_monitor(self, root_context, laps=None, outcome=None):
        """A Simulator monitor callback and the RunOutcome it fills in."""
        outcome = outcome or RunOutcome()
        context = self.GetMyContextFromRoot(root_context)

        def monitor(root):
            lateral = self._frenet.Eval(context)[1]
            if not abs(lateral) <= self._track.half_width:
                outcome.crashed = True
                outcome.crash_time_s = root.get_time()
                outcome.crash_position = self._state_port.Eval(context)[:2].tolist()
                return EventStatus.ReachedTermination(self, "the car left the track")
            if laps is not None and self._progress.Eval(context)[0] >= laps:
                outcome.finished = True
                return EventStatus.ReachedTermination(self, f"{laps} laps completed")
            return EventStatus.DidNothing()

        return monitor, outcome
