"""TrackDepartureMonitor: flags a car about to leave the track, whoever is driving it."""

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ebnn_drake.config import MonitorConfig
from ebnn_drake.dynamics import NUM_STATES


class TrackDepartureMonitor(LeafSystem):
    """A check of the car's estimated pose against the track: the ensemble's last line of
    defence when every learner is confidently wrong (on an oval they never saw, say).

    .. pydrake_system::

        name: TrackDepartureMonitor
        input_ports:
        - estimate
        output_ports:
        - departing

    ``estimate`` is a 7-vector state of the car (the GpsInnovationMonitor's: the last fix it
    passed, dead-reckoned to this tick; NaN before the first). ``departing`` is 1.0 where that
    state, carried ``departure_horizon_s`` ahead at its lateral velocity across the track
    (body velocity turned by the heading error), lies more than ``departure_fraction`` of the
    track's half width off the centre line, else 0.0 (also for a non-finite estimate). The
    ensemble adds it to every learner's suspect flag, so the fail-safe stop takes over; it
    drives on once the prediction is back inside (a car turned back towards the line). It
    knows nothing of any learner or fault.
    """

    def __init__(self, track, config=None):
        super().__init__()
        config = config or MonitorConfig()
        self._track = track
        self._limit = config.departure_fraction * track.half_width
        self._horizon = config.departure_horizon_s
        self._estimate = self.DeclareVectorInputPort("estimate", NUM_STATES)
        self.DeclareVectorOutputPort(  # Cached until the estimate changes (once a tick).
            "departing", BasicVector(1), self._calc_departing,
            {self.input_port_ticket(self._estimate.get_index())})

    def predicted_lateral(self, state):
        """The lateral error (m, + = left) of ``state`` carried the horizon ahead."""
        _, lateral, heading = (float(v) for v in self._track.frenet(state))
        across = state[4] * np.sin(heading) + state[5] * np.cos(heading)
        return lateral + self._horizon * across

    def _calc_departing(self, context, output):
        state = np.asarray(self._estimate.Eval(context), dtype=float)
        departing = bool(np.all(np.isfinite(state))
                         and abs(self.predicted_lateral(state)) > self._limit)
        output.SetAtIndex(0, float(departing))
