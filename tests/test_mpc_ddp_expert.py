"""MpcDdpExpert: the 20 Hz update, the held output, and a closed-loop lap on a small oval."""

import numpy as np
import pytest
from conftest import SMALL_TRACK
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import LogVectorOutput

from ebnn_drake.config import TICK_S, Config
from ebnn_drake.ddp import DdpSolver
from ebnn_drake.systems.mpc_ddp_expert import MpcDdpExpert
from ebnn_drake.systems.vehicle_plant import VehiclePlant
from ebnn_drake.track import OvalTrack, unwrap_progress

SMALL_OVAL = Config(track=SMALL_TRACK)


def test_ports_and_discrete_update():
    expert = MpcDdpExpert(SMALL_OVAL)
    assert expert.get_input_port().get_name() == "state"
    assert expert.get_output_port().get_name() == "control"
    assert not expert.HasDirectFeedthrough(0, 0)
    context = expert.CreateDefaultContext()
    x0 = OvalTrack(SMALL_OVAL.track).start_state(3.0)
    x0[1] += 0.4
    expert.get_input_port().FixValue(context, x0)
    np.testing.assert_array_equal(expert.get_output_port().Eval(context), [0.0, 0.0])

    update = expert.EvalUniquePeriodicDiscreteUpdate(context)
    expected = DdpSolver(SMALL_OVAL).solve(x0)  # A fresh context starts cold, like this.
    np.testing.assert_allclose(update.get_vector(0).CopyToVector(), expected)
    assert len(expert.solve_times_ms) == 1

    context.SetDiscreteState(update)
    np.testing.assert_allclose(expert.get_output_port().Eval(context), expected)
    assert context.get_discrete_state(1).GetAtIndex(0) == 1.0  # The warm start is stored.


def closed_loop():
    """Plant + expert on the small oval, from rest at the start line (not yet built)."""
    track = OvalTrack(SMALL_OVAL.track)
    builder = DiagramBuilder()
    plant = builder.AddSystem(VehiclePlant(SMALL_OVAL.vehicle, track.start_state()))
    expert = builder.AddSystem(MpcDdpExpert(SMALL_OVAL, track))
    builder.Connect(plant.GetOutputPort("state"), expert.GetInputPort("state"))
    builder.Connect(expert.GetOutputPort("control"), plant.GetInputPort("control"))
    return track, builder, plant, expert


@pytest.fixture(scope="module")
def small_oval_lap():
    track, builder, plant, expert = closed_loop()
    state_log = LogVectorOutput(plant.get_output_port(), builder, TICK_S)
    control_log = LogVectorOutput(expert.get_output_port(), builder, TICK_S)
    simulator = Simulator(builder.Build())
    simulator.AdvanceTo(1.1 * track.lap_length / SMALL_OVAL.target_speed_mps + 2.0)
    context = simulator.get_context()
    return track, state_log.FindLog(context), control_log.FindLog(context), expert


def test_closed_loop_lap_on_small_oval(small_oval_lap):
    track, states, controls, expert = small_oval_lap
    s, e, _ = track.frenet(states.data().T)
    assert unwrap_progress(s, track.lap_length)[-1] > track.lap_length
    assert np.abs(e).max() < 0.5 * track.half_width
    assert np.all(np.abs(controls.data()) <= 1.0)
    assert len(expert.solve_times_ms) == pytest.approx(states.sample_times()[-1] / TICK_S, abs=2)


def test_zero_tick_latency():
    # The control held on [t_k, t_k+1) is solved from the state measured at t_k.
    _, builder, plant, expert = closed_loop()
    simulator = Simulator(builder.Build())
    plant_context = plant.GetMyContextFromRoot(simulator.get_mutable_context())
    expert_context = expert.GetMyContextFromRoot(simulator.get_mutable_context())
    reference = DdpSolver(SMALL_OVAL)
    simulator.Initialize()
    for k in range(3):
        # Here t = t_k and the update events at t_k are still pending.
        x_k = plant.get_output_port().Eval(plant_context)
        reference.plan_from_vector(expert_context.get_discrete_state(1).value())
        expected = reference.solve(x_k)
        simulator.AdvanceTo((k + 0.5) * TICK_S)
        assert len(expert.solve_times_ms) == k + 1
        np.testing.assert_allclose(expert.get_output_port().Eval(expert_context), expected)
        simulator.AdvanceTo((k + 1) * TICK_S)
    assert expected[1] > 0.9  # From rest: full throttle from the first tick on.
