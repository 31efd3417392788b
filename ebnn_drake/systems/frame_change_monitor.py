"""FrameChangeMonitor: flags a camera frame that has stopped changing."""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem

from ebnn_drake.config import TICK_S, CameraConfig, GpsConfig, MonitorConfig
from ebnn_drake.systems.gps_innovation_monitor import noise_scales


class FrameChangeMonitor(LeafSystem):
    """A check of a camera's stream against itself, beside that camera's learner.

    .. pydrake_system::

        name: FrameChangeMonitor
        input_ports:
        - image
        - speed (optional)
        output_ports:
        - suspect

    At each 20 Hz tick the (H, W, 3) uint8 frame on ``image`` is compared with the previous
    tick's: ``suspect`` (held, like the learners' outputs) is 1.0 when their mean absolute
    difference is below ``frame_min_change_levels`` gray levels, else 0.0 (0.0 on the first
    tick). The camera of a moving car sees a new frame every tick; one that repeats itself is
    stale. A standing car's camera cannot show that it is live, nor does a stale frame of a
    standing car mislead: so where ``speed`` (the GpsInnovationMonitor's estimate of the car's
    speed) is connected, a frame is judged only while that speed is known and at least
    ``frame_min_speed_mps``; unconnected, always. (Unknown: the GPS has not given a fix the
    monitor passed. Judged then, the frames of a car standing at its start with its GPS out
    would pass every camera over, and the car would never start.) A stream flagged stale stays
    flagged while its frames do not change, whatever the speed (``frame_stale_until_change``):
    a car that slows down below it, as in the fail-safe stop, does not make a stale camera
    live, and it must show a changed frame to be trusted again (a frozen frame taken at speed
    differs from the live one when the fault ends). With ``frame_min_travel_m`` > 0 a slow
    car's frame is judged too, against the last frame that changed, once the car has moved
    that far (by its estimated speed) since: a creeping car's camera shows its motion over
    a few ticks, where one tick's change is too small to tell (a standing car moves no
    distance, and its frames stay unjudged). The distance counts only speeds of at least
    ``frame_travel_min_speed_mps`` (scaled by the GpsConfig's velocity noise like the GPS
    monitor's limits): a standing car's estimated speed is its fixes' noise, which would
    otherwise add up to the distance in about two seconds. With ``frame_flag_repeats`` a frame
    equal in every pixel to the one a tick before is suspect as soon as the car moves (its
    estimated speed at least that floor), whatever the distance: a live camera of a moving car
    never repeats its frame exactly, a frozen one does.

    The reference frame, the distance and the flag are discrete state, updated with the
    other systems' discrete updates: at a tick every system reads the flag of the tick
    before, as it reads the learners' held outputs. (Held in an unrestricted update, the flag
    reached the selector's memory and the GPS monitor's dead reckoning a tick before the
    learners' outputs did: they integrated a control never applied on each tick it changed.)
    """

    def __init__(self, config=None, camera_config=None, gps_config=None):
        super().__init__()
        config = config or MonitorConfig()
        self._limit = config.frame_min_change_levels
        self._min_speed = config.frame_min_speed_mps
        self._latch = config.frame_stale_until_change
        self._travel = config.frame_min_travel_m
        self._travel_min_speed = config.frame_travel_min_speed_mps * noise_scales(
            gps_config or GpsConfig())[2]
        self._repeats = config.frame_flag_repeats
        c = camera_config or CameraConfig()
        self._shape = (c.height_px, c.width_px, 3)
        self._image = self.DeclareAbstractInputPort(
            "image", AbstractValue.Make(np.zeros(self._shape, np.uint8)))
        self._speed = self.DeclareVectorInputPort("speed", 1)
        # The frame compared with (the previous one, or below the speed the last that
        # changed: NaN before the first) and the distance moved since it.
        self._reference = self.DeclareDiscreteState(np.full(np.prod(self._shape), np.nan))
        self._moved = self.DeclareDiscreteState(1)
        if self._repeats:  # The frame of the tick before (NaN before the first).
            self._previous = self.DeclareDiscreteState(np.full(np.prod(self._shape), np.nan))
        self._suspect = self.DeclareDiscreteState(1)
        self.DeclarePeriodicDiscreteUpdateEvent(TICK_S, 0.0, self._update)
        self.DeclareStateOutputPort("suspect", self._suspect)

    def _update(self, context, discrete_state):
        image = np.asarray(self._image.Eval(context))
        reference = context.get_discrete_state(self._reference).get_value()
        if image.size != reference.size:
            raise ValueError(f"FrameChangeMonitor: a frame of shape {image.shape}, expected "
                             f"{self._shape} (the CameraConfig it was built with)")
        frame = image.astype(float).ravel()
        connected = self._speed.HasValue(context)
        speed = self._speed.Eval(context)[0] if connected else np.nan
        unknown = connected and self._min_speed > 0 and np.isnan(speed)
        fast = not speed < self._min_speed and not unknown
        moving = connected and speed >= self._travel_min_speed
        moved = context.get_discrete_state(self._moved).get_value()[0] + (
            speed * TICK_S if moving else 0.0)
        judged = fast or (self._travel > 0 and not unknown and moved >= self._travel - 1e-12)
        if self._repeats:
            judged = judged or (moving and np.array_equal(
                frame, context.get_discrete_state(self._previous).get_value()))
            discrete_state.set_value(self._previous, frame)
        stale = self._latch and context.get_discrete_state(self._suspect).get_value()[0] > 0.5
        unchanged = not np.isnan(reference[0]) and np.abs(frame - reference).mean() < self._limit
        keep = self._travel > 0 and not fast and unchanged  # Below the speed: the last change.
        discrete_state.set_value(self._reference, reference if keep else frame)
        discrete_state.set_value(self._moved, [moved if keep else 0.0])
        discrete_state.set_value(self._suspect, [float((judged or stale) and unchanged)])
