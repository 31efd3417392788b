"""FaultSchedule: turns a Scenario into the fault input of each sensor over time."""

import numpy as np
from pydrake.systems.framework import LeafSystem

from ebnn_drake.faults import FAULT_PORT_SIZE, SENSORS


class FaultSchedule(LeafSystem):
    """Outputs, per sensor, the fault [code, probability] active now under a Scenario.

    .. pydrake_system::

        name: FaultSchedule
        input_ports:
        - lap_progress
        output_ports:
        - gps_fault
        - left_fault
        - right_fault

    ``lap_progress`` is the number of laps completed (a float, from LapMonitor's ``progress``);
    windows in laps compare against it, windows in seconds against the context time. Where
    windows overlap on one sensor the last one listed wins. Outside every window the output is
    [0, 0] (healthy).
    """

    def __init__(self, scenario):
        super().__init__()
        self.scenario = scenario.validate()
        self._progress_port = self.DeclareVectorInputPort("lap_progress", 1)
        for sensor in SENSORS:
            self.DeclareVectorOutputPort(
                f"{sensor}_fault", FAULT_PORT_SIZE,
                lambda context, output, sensor=sensor: output.SetFromVector(
                    self.fault_at(sensor, context.get_time(), self._laps(context))))

    def _laps(self, context):
        return self._progress_port.Eval(context)[0]

    def fault_at(self, sensor, time_s, laps):
        """[code, probability] of `sensor` at this time and lap progress."""
        value = np.zeros(FAULT_PORT_SIZE)
        for window in self.scenario.windows:
            now = laps if window.unit == "laps" else time_s
            if window.sensor == sensor and window.start <= now < window.end:
                value[:] = window.code(), window.probability
        return value
