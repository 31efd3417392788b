"""ReadingHistory stacks a sensor's last readings for a learner with temporal context, the
same way training stacks them (dataset.stack_history), and the builder puts it in front of
such a learner."""

import numpy as np
import pytest
import torch
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, Integrator

from ebnn_drake import builder as b
from ebnn_drake.config import TICK_S
from ebnn_drake.learning.dataset import stack_history
from ebnn_drake.learning.models import build_model, model_spec
from ebnn_drake.simulation import producer_of
from ebnn_drake.systems.reading_history import ReadingHistory


def ramp_history(count):
    """A ReadingHistory of the 2-vector [t, -t] (an integrator of [1, -1]) and its context."""
    builder = DiagramBuilder()
    ramp = builder.AddSystem(Integrator(2))
    builder.Connect(builder.AddSystem(ConstantVectorSource([1.0, -1.0])).get_output_port(),
                    ramp.get_input_port())
    history = builder.AddSystem(ReadingHistory((2,), count))
    builder.Connect(ramp.get_output_port(), history.GetInputPort("reading"))
    simulator = Simulator(builder.Build())
    simulator.Initialize()
    return simulator, history


@pytest.mark.parametrize("count", [2, 3])
def test_the_history_is_this_ticks_reading_then_the_ticks_before_it(count):
    simulator, history = ramp_history(count)
    port = history.GetOutputPort("history")
    context = history.GetMyContextFromRoot(simulator.get_context())
    np.testing.assert_allclose(port.Eval(context), np.tile([0.0, -0.0], count))  # The first.
    for k in range(1, 6):
        # The policies read at the tick, before this tick's shift (discrete updates see the
        # state from before them): what a consumer reads at tick k.
        simulator.AdvanceTo(k * TICK_S - 1e-9)
        t = k * TICK_S
        older = [max(k - 1 - j, 0) * TICK_S for j in range(count - 1)]
        expected = np.concatenate([[t, -t]] + [[s, -s] for s in older])
        np.testing.assert_allclose(port.Eval(context), expected, atol=1e-6)


def test_an_image_history_stacks_along_the_channels_and_keeps_uint8():
    builder = DiagramBuilder()
    history = builder.AddSystem(ReadingHistory((4, 8, 3), 2, np.uint8))
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    sub = history.GetMyMutableContextFromRoot(context)
    frame = np.random.default_rng(0).integers(0, 256, (4, 8, 3), dtype=np.uint8)
    history.GetInputPort("reading").FixValue(sub, frame)
    simulator = Simulator(diagram, context)
    simulator.Initialize()
    out = history.GetOutputPort("history").Eval(sub)
    assert out.dtype == np.uint8 and out.shape == (4, 8, 6)
    np.testing.assert_array_equal(out, np.concatenate([frame, frame], -1))
    with pytest.raises(ValueError, match=r"reading of shape \(4, 8\), expected \(4, 8, 3\)"):
        history.GetInputPort("reading").FixValue(sub, frame[..., 0].copy())
        history.GetOutputPort("history").Eval(sub)


def test_a_history_needs_two_readings_or_more():
    with pytest.raises(ValueError, match="count >= 2"):
        ReadingHistory((7,), 1)


def test_training_stacks_within_an_episode_as_the_system_does_in_a_run():
    readings = np.arange(6, dtype=float)[:, None]  # Two episodes of three ticks.
    new = np.array([True, False, False, True, False, False])
    np.testing.assert_array_equal(stack_history(readings, new, 2)[:, 1], [0, 0, 1, 3, 3, 4])
    np.testing.assert_array_equal(stack_history(readings, new, 3)[:, 2], [0, 0, 0, 3, 3, 3])
    assert stack_history(readings, new, 1) is readings


def test_the_builder_puts_a_history_in_front_of_a_learner_with_context(world_builder):
    builder, world = world_builder
    torch.manual_seed(0)
    models = {learner: build_model(model_spec(learner, "tiny", readings=2))
              for learner in ("gps", "left")}
    policies = {learner: b.add_policy(builder, world, learner, model)
                for learner, model in models.items()}
    b.connect_controller(builder, world, policies["gps"].GetOutputPort("control"))
    diagram = builder.Build()
    assert producer_of(diagram, policies["gps"], "observation") == \
        "'gps_history' (output 'history')"
    history = diagram.GetSubsystemByName("left_history")
    assert producer_of(diagram, history, "reading") == "'left_camera' (output 'image')"
    simulator = Simulator(diagram)
    simulator.AdvanceTo(3 * TICK_S)  # The policies run on the stacked readings.
    context = policies["left"].GetMyContextFromRoot(simulator.get_context())
    assert np.isfinite(policies["left"].GetOutputPort("variance").Eval(context)).all()
