"""ImageLogSink: samples its image inputs at every 20 Hz tick; keeps copies or hands them on."""

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, LeafSystem

from ebnn_drake.config import TICK_S
from ebnn_drake.systems.image_log_sink import ImageLogSink


class Frames(LeafSystem):
    """An image whose pixels hold the tick index, rewritten in place on every evaluation (as
    a renderer may reuse its buffer)."""

    def __init__(self):
        super().__init__()
        self.DeclareAbstractOutputPort(
            "image", lambda: AbstractValue.Make(np.zeros((2, 3, 3), np.uint8)), self._calc)

    def _calc(self, context, output):
        output.get_mutable_value()[:] = round(context.get_time() / TICK_S)


def run(seconds=0.2, **kwargs):
    builder = DiagramBuilder()
    sink = builder.AddSystem(ImageLogSink(["left", "right"], **kwargs))
    for name in ("left", "right"):
        frames = builder.AddSystem(Frames())
        builder.Connect(frames.get_output_port(), sink.GetInputPort(name))
    Simulator(builder.Build()).AdvanceTo(seconds)
    return sink


def test_keeps_a_copy_of_every_tick():
    sink = run(keep=True)
    assert sink.times == pytest.approx([0.0, 0.05, 0.1, 0.15, 0.2])
    for name in ("left", "right"):
        assert [int(image[0, 0, 0]) for image in sink.images[name]] == [0, 1, 2, 3, 4]


def test_hands_each_tick_to_the_callback_without_keeping():
    seen = []
    sink = run(on_tick=lambda t, frames: seen.append(
        (round(t, 2), sorted(frames), int(frames["right"][0, 0, 0]))))
    assert seen == [(0.0, ["left", "right"], 0), (0.05, ["left", "right"], 1),
                    (0.1, ["left", "right"], 2), (0.15, ["left", "right"], 3),
                    (0.2, ["left", "right"], 4)]
    assert sink.times == [] and sink.images == {"left": [], "right": []}
