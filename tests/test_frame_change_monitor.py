import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, LeafSystem

from ebnn_drake.config import TICK_S, CameraConfig, GpsConfig, MonitorConfig
from ebnn_drake.systems.frame_change_monitor import FrameChangeMonitor

SHAPE = (CameraConfig().height_px, CameraConfig().width_px, 3)


def suspects(frames, speeds=None, gps_config=None, **config):
    monitor = FrameChangeMonitor(MonitorConfig(enabled=True, **config), gps_config=gps_config)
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
    assert suspects(frames, speeds) == [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0]  # 0.3 m/s: moving.
    assert suspects(frames, speeds, frame_flag_repeats=False) == [
        0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0]


def test_a_stale_stream_stays_suspect_until_it_changes():
    """Flagged while the car moves, a frame that still does not change stays suspect when the
    car slows or its speed is lost; a changed frame clears it, and a slow car's repeated
    frames after that are not judged. With frame_stale_until_change (and frame_flag_repeats)
    off: the rule before."""
    frames = [frame(0), frame(2), frame(2), frame(2), frame(2), frame(9), frame(9), frame(9)]
    speeds = [5.0, 5.0, 5.0, 0.2, np.nan, 0.1, 0.0, 0.0]
    assert suspects(frames, speeds) == [0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0]
    assert suspects(frames, speeds, frame_stale_until_change=False, frame_flag_repeats=False) == [
        0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]


class FlagReader(LeafSystem):
    """Records, at each 20 Hz discrete update, the flag it reads (as the selector's memory and
    the GPS monitor's dead reckoning do)."""

    def __init__(self):
        super().__init__()
        self.flag = self.DeclareVectorInputPort("flag", 1)
        self.read = []
        self.DeclarePeriodicDiscreteUpdateEvent(
            TICK_S, 0.0, lambda context, _: self.read.append(self.flag.Eval(context)[0]))


def test_a_discrete_update_reads_the_flag_of_the_tick_before():
    """Like every held output, the flag a tick's updates read is the one computed at the tick
    before: not this tick's, which the learners' outputs have not caught up with yet."""
    builder = DiagramBuilder()
    monitor = builder.AddSystem(FrameChangeMonitor(MonitorConfig(enabled=True)))
    reader = builder.AddSystem(FlagReader())
    builder.Connect(monitor.GetOutputPort("suspect"), reader.get_input_port())
    builder.ExportInput(monitor.GetInputPort("image"), "image")
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    flags = []
    for k, value in enumerate([0, 2, 2, 2, 8, 10]):
        diagram.get_input_port().FixValue(context, AbstractValue.Make(frame(value)))
        simulator.AdvanceTo(k * TICK_S + 1e-9)
        flags.append(monitor.GetOutputPort("suspect").Eval(
            monitor.GetMyContextFromRoot(context))[0])
    assert flags == [0.0, 0.0, 1.0, 1.0, 0.0, 0.0]
    assert reader.read == [0.0] + flags[:-1]


def test_a_frame_of_the_wrong_shape_is_a_clear_error():
    with pytest.raises(ValueError, match="a frame of shape"):
        suspects([np.zeros((32, 32, 3), np.uint8)])


def creeping(ticks, step):
    """Frames of a camera whose picture changes by ``step`` gray levels (mean) a tick: each
    tick the next share ``step`` of the pixels (cyclically) is a level brighter."""
    flat = np.zeros(int(np.prod(SHAPE)), np.uint8)
    chunk = round(step * flat.size)
    out = [flat.reshape(SHAPE).copy()]
    for k in range(1, ticks):
        flat[(np.arange(chunk) + (k - 1) * chunk) % flat.size] += 1
        out.append(flat.reshape(SHAPE).copy())
    return out


def travel_rule(frames, speeds, gps_config=None, **config):
    """suspects() with exact repeats left to the travel rule (frame_flag_repeats off)."""
    return suspects(frames, speeds, gps_config, frame_flag_repeats=False, **config)


def test_with_a_travel_a_creeping_car_s_stale_frame_is_flagged():
    """frame_min_travel_m: below the judging speed a frame is judged once the car has moved
    that far since the last frame that changed: a frozen frame at 0.2 m/s is flagged on the
    first tick the car has moved 2.5 cm since (1 cm a tick: the third), a live camera whose
    picture changes by less than the limit a tick but more over the distance is not, and a
    standing car's are never."""
    frozen, slow = [frame(5)] * 6, [0.2] * 6
    assert travel_rule(frozen, slow) == [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]  # The default 2.5 cm.
    # The rule before: not judged below 0.5 m/s.
    assert travel_rule(frozen, slow, frame_min_travel_m=0.0) == [0.0] * 6
    live = creeping(8, 0.3)  # 0.3 levels a tick; 0.6 over two.
    assert suspects(live, [0.2] * 8) == [0.0] * 8
    assert suspects(live, [5.0] * 8) == [0.0] + [1.0] * 7  # Judged tick by tick it would be.
    assert suspects(frozen, [0.0] * 6) == [0.0] * 6
    assert suspects(frozen, [np.nan] * 6) == [0.0] * 6


def test_a_standing_car_s_speed_noise_adds_no_travel():
    """A standing car's estimated speed is its fixes' velocity noise (about 0.012 m/s): below
    frame_travel_min_speed_mps it adds no distance, so the live frames of a car standing for
    a minute are never judged. Counting every speed (0, the rule before) they were flagged
    after about two seconds; a GPS 10x noisier raises the floor with it."""
    standing, noise = [frame(5)] * 1200, np.abs(np.random.default_rng(0).normal(0.012, 0.005, 1200))
    assert max(suspects(standing, noise)) == 0.0
    before = travel_rule(standing, noise, frame_travel_min_speed_mps=0.0)
    assert before.index(1.0) in range(30, 60)
    creep = [frame(5)] * 6
    assert travel_rule(creep, [0.2] * 6) == [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]  # Above the floor.
    noisy = GpsConfig(velocity_noise_mps=0.05)  # 5x: the floor is 0.25 m/s.
    assert suspects(creep, [0.2] * 6, noisy) == [0.0] * 6
    assert travel_rule(creep, [0.3] * 6, noisy) == [0.0, 0.0, 1.0, 1.0, 1.0, 1.0]  # 1.5 cm a tick.


def test_an_exact_repeat_of_a_moving_car_is_flagged_at_once():
    """A frozen frame at 0.2 m/s is suspect on its first repeat (the travel rule alone waits for
    2.5 cm: the third tick); a frame that changed by one pixel is no repeat, and a standing
    car's exact repeat (below frame_travel_min_speed_mps) or one at an unknown speed is not
    judged."""
    frozen, slow = [frame(5)] * 4, [0.2] * 4
    assert suspects(frozen, slow, frame_flag_repeats=False) == [0.0, 0.0, 0.0, 1.0]
    assert suspects(frozen, slow) == [0.0, 1.0, 1.0, 1.0]
    live = creeping(4, 1 / frame(0).size)  # One pixel a level brighter each tick.
    assert suspects(live, slow) == suspects(live, slow, frame_flag_repeats=False) == [
        0.0, 0.0, 0.0, 1.0]  # Only the travel rule's flag, after 2.5 cm below the limit.
    assert suspects(frozen, [0.02] * 4) == [0.0] * 4
    assert suspects(frozen, [np.nan] * 4) == [0.0] * 4
