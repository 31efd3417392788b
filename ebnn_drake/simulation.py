"""Running a built diagram: the Simulator to the end of a drive, and its 20 Hz logs as arrays."""

import time

import numpy as np
from pydrake.geometry import MeshcatVisualizer
from pydrake.systems.analysis import Simulator, SimulatorStatus
from tqdm import tqdm

from ebnn_drake.config import TICK_S
from ebnn_drake.systems.vehicle_plant import NonFiniteControlError


class DriveError(RuntimeError):
    """A run could not go on (e.g. a non-finite control); the message names the cause."""


def producer_of(diagram, system, input_name):
    """'name' output 'port' of the system whose output feeds `system`'s input `input_name`."""
    port_index = system.GetInputPort(input_name).get_index()
    for (sink, index), (source, output) in diagram.connection_map().items():
        if sink is system and index == port_index:
            return f"{source.get_name()!r} (output {source.get_output_port(output).get_name()!r})"
    return "an unconnected port"


def time_limit(world, laps):
    """A generous time limit for `laps` laps: half the target speed on average, plus 5 s."""
    return laps * world.track.lap_length / (0.5 * world.config.target_speed_mps) + 5.0


def simulate(diagram, world, laps, max_time_s=None, meshcat=None, realtime_rate=0.0,
             progress=True):
    """Runs until `laps` laps are done, the car leaves the track, or `max_time_s`
    (default: time_limit).

    Returns (simulator, RunOutcome, wall seconds, simulated seconds timed). A non-finite
    control raises DriveError naming the system that produced it.
    """
    simulator = Simulator(diagram)
    simulator.set_target_realtime_rate(realtime_rate)
    monitor, outcome = world.lap_monitor.make_monitor(simulator.get_mutable_context(), laps)
    simulator.set_monitor(monitor)
    if max_time_s is None:
        max_time_s = time_limit(world, laps)
    progress_port = world.lap_monitor.GetOutputPort("progress")
    monitor_context = world.lap_monitor.GetMyContextFromRoot(simulator.get_context())
    visualizer = meshcat_visualizer(diagram) if meshcat is not None else None
    if visualizer is not None:
        visualizer.StartRecording(set_transforms_while_recording=realtime_rate > 0)
    try:
        simulator.Initialize()
        # The first tick compiles and warms up (numba, VTK); it is not part of the rate.
        simulator.AdvanceTo(TICK_S)
        start, start_time = time.perf_counter(), simulator.get_context().get_time()
        with tqdm(total=laps, unit="lap", disable=not progress, desc="driving", mininterval=2.0,
                  bar_format="{l_bar}{bar}| {n:.2f}/{total} laps [{elapsed}<{remaining}]") as bar:
            while simulator.get_context().get_time() < max_time_s:
                status = simulator.AdvanceTo(
                    min(simulator.get_context().get_time() + 1.0, max_time_s))
                bar.update(min(progress_port.Eval(monitor_context)[0], laps) - bar.n)
                if status.reason() == SimulatorStatus.ReturnReason.kReachedTerminationCondition:
                    break
    except NonFiniteControlError as e:
        source = producer_of(diagram, world.plant, "control")
        raise DriveError(f"{e}; it was produced by {source}") from None
    wall = time.perf_counter() - start
    timed = simulator.get_context().get_time() - start_time
    if visualizer is not None:
        visualizer.StopRecording()
        visualizer.PublishRecording()
    return simulator, outcome, wall, timed


def meshcat_visualizer(diagram):
    """The diagram's MeshcatVisualizer, or None."""
    return next((s for s in diagram.GetSystems() if isinstance(s, MeshcatVisualizer)), None)


def tick_logs(logs, root_context):
    """Arrays sampled at the 20 Hz ticks: {'time', name: (ticks, size)}.

    A log sink publishes before the discrete updates of its tick, so a controller's output
    logged at tick k is what it applied over [t_(k-1), t_k). This shifts those (logs.controls)
    by one so that row k holds the sensors read at t_k and the control applied over
    [t_k, t_(k+1)); the last row's control, not yet computed when the run ended, is NaN.
    """
    arrays = {}
    for name, sink in logs.vectors.items():
        log = sink.FindLog(root_context)
        data = log.data().T
        if name in logs.controls:
            data = np.vstack([data[1:], np.full((1, data.shape[1]), np.nan)])
        arrays[name] = data
        arrays["time"] = log.sample_times()
    return arrays
