import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.analysis import Simulator

from ebnn_drake.config import TICK_S, CameraConfig, MonitorConfig
from ebnn_drake.systems.frame_change_monitor import FrameChangeMonitor

SHAPE = (CameraConfig().height_px, CameraConfig().width_px, 3)


def suspects(frames, speeds=None, **config):
    monitor = FrameChangeMonitor(MonitorConfig(enabled=True, **config))
    context = monitor.CreateDefaultContext()
    simulator = Simulator(monitor, context)
    out = []
    for k, frame in enumerate(frames):
        monitor.GetInputPort("image").FixValue(context, AbstractValue.Make(frame))
        if speeds is not None:
            monitor.GetInputPort("speed").FixValue(context, [speeds[k]])
        simulator.AdvanceTo(k * TICK_S + 1e-9)  # The 20 Hz update of tick k.
        out.append(monitor.GetOutputPort("suspect").Eval(context)[0])
    return out


def frame(value):
    return np.full(SHAPE, value, np.uint8)


def test_a_frame_that_stops_changing_is_suspect():
    assert suspects([frame(2 * k) for k in range(4)]) == [0.0] * 4  # 2 levels a tick.
    assert suspects([frame(0), frame(2), frame(2), frame(2), frame(8)]) == [
        0.0, 0.0, 1.0, 1.0, 0.0]
    nearly = frame(10)
    nearly[0, 0, 0] = 11  # One pixel: a mean change far below half a gray level.
    assert suspects([frame(10), nearly]) == [0.0, 1.0]


def test_the_frames_of_a_standing_car_are_not_judged():
    """Given the car's speed (the GPS monitor's estimate), a repeated frame is suspect only
    while the car is known to move: not while its speed is unknown (no passed fix yet), or a
    car standing at its start with the GPS out could never start."""
    frames = [frame(0), frame(2)] + [frame(2)] * 5
    speeds = [0.0, 0.2, 0.0, np.nan, 0.3, 5.0, 5.0]
    assert suspects(frames, speeds) == [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0]


def test_a_stale_stream_stays_suspect_until_it_changes():
    """Flagged while the car moves, a frame that still does not change stays suspect when the
    car slows or its speed is lost; a changed frame clears it, and a slow car's repeated
    frames after that are not judged. With frame_stale_until_change off: the rule before."""
    frames = [frame(0), frame(2), frame(2), frame(2), frame(2), frame(9), frame(9), frame(9)]
    speeds = [5.0, 5.0, 5.0, 0.2, np.nan, 0.1, 0.0, 0.0]
    assert suspects(frames, speeds) == [0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0]
    assert suspects(frames, speeds, frame_stale_until_change=False) == [
        0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
