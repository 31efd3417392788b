import numpy as np
import pytest
from conftest import SMALL_TRACK
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, EventStatus
from pydrake.systems.primitives import ConstantVectorSource

from ebnn_drake.systems.lap_monitor import LapMonitor
from ebnn_drake.systems.vehicle_plant import VehiclePlant
from ebnn_drake.track import OvalTrack

TRACK = OvalTrack(SMALL_TRACK)


def test_frenet_output():
    monitor = LapMonitor(TRACK)
    context = monitor.CreateDefaultContext()
    monitor.GetInputPort("state").FixValue(context, [1.0, -5.4, 0.1, 0, 5, 0, 0])
    np.testing.assert_allclose(monitor.GetOutputPort("frenet").Eval(context), [1.0, -0.4, 0.1])


def test_progress_counts_through_the_start_line():
    monitor = LapMonitor(TRACK)
    context = monitor.CreateDefaultContext()
    state = monitor.GetInputPort("state")
    for s in np.linspace(0.0, 1.5 * TRACK.lap_length, 200):
        xy = TRACK.point(s)
        state.FixValue(context, [xy[0], xy[1], 0, 0, 5, 0, 0])
        context.SetDiscreteState(monitor.EvalUniquePeriodicDiscreteUpdate(context).value())
    assert monitor.GetOutputPort("progress").Eval(context)[0] == pytest.approx(1.5)


def _drive_straight(monitor_laps=None):
    builder = DiagramBuilder()
    plant = builder.AddSystem(VehiclePlant(initial_state=TRACK.start_state(4.0)))
    throttle = builder.AddSystem(ConstantVectorSource([0.0, 0.3]))  # No steering: off the end.
    builder.Connect(throttle.get_output_port(), plant.get_input_port())
    monitor = builder.AddSystem(LapMonitor(TRACK))
    builder.Connect(plant.get_output_port(), monitor.GetInputPort("state"))
    simulator = Simulator(builder.Build())
    callback, outcome = monitor.make_monitor(simulator.get_mutable_context(), monitor_laps)
    simulator.set_monitor(callback)
    status = simulator.AdvanceTo(20.0)
    return simulator, status, outcome


def test_leaving_the_track_terminates_as_a_crash():
    simulator, status, outcome = _drive_straight()
    assert status.reason() == status.ReturnReason.kReachedTerminationCondition
    assert outcome.crashed and not outcome.finished
    assert outcome.crash_time_s == pytest.approx(simulator.get_context().get_time())
    assert 1.0 < outcome.crash_time_s < 5.0
    assert abs(TRACK.project(outcome.crash_position)[1]) > TRACK.half_width - 1e-3


def test_monitor_does_nothing_on_track():
    monitor = LapMonitor(TRACK)
    builder = DiagramBuilder()
    builder.AddSystem(monitor)
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    monitor.GetInputPort("state").FixValue(monitor.GetMyContextFromRoot(context),
                                           TRACK.start_state(5.0))
    callback, outcome = monitor.make_monitor(context, laps=3)
    assert callback(context).severity() == EventStatus.Severity.kDidNothing
    assert not outcome.crashed
