"""CameraImage: a rendered RGBA frame → the policy's RGB array, with injected camera faults."""

import cv2
import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem
from pydrake.systems.sensors import ImageRgba8U

from ebnn_drake.config import TICK_S, CameraConfig
from ebnn_drake.fault_effects import CAMERA_EFFECTS
from ebnn_drake.faults import FAULT_PORT_SIZE, CameraFault, fault_present, tick_rng

SENSOR_NOISE = 1  # tick_rng's draw of the sensor noise, apart from the fault's.


class CameraImage(LeafSystem):
    """Drops alpha, resizes to the configured size and applies the camera fault.

    .. pydrake_system::

        name: CameraImage
        input_ports:
        - rgba
        - fault
        output_ports:
        - image
        - fault_present
        - fault_deviation

    ``rgba`` is an ImageRgba8U (RgbdSensor's ``color_image``) with the output's aspect ratio;
    a different size is resized with cv2.INTER_AREA (so rendering larger anti-aliases). The
    output ``image`` is an abstract value holding a uint8 numpy array of shape
    (height_px, width_px, 3); treat it as read-only.

    ``fault`` is [code, probability] (ebnn_drake.faults). Each fault is present on a 20 Hz
    tick with the given probability, drawn from ``tick_rng(seed, stream, t)``, so
    re-evaluating within a tick gives the same image; ``fault_present`` is 1.0 on the ticks
    where the fault was applied. Severities are CameraConfig's:

    - BARS: gray rows (period, thickness, gray) at a phase drawn per tick;
    - BLACKOUT: zeros;
    - FROZEN: the frame of the first tick of a run of consecutive FROZEN ticks, repeated
      until the run ends (held in an abstract state by a 20 Hz unrestricted update, which
      reads the frame only on a run's first tick);
    - BLUR: a box blur of ``blur_kernel_px``;
    - OVEREXPOSURE: pixel values times ``overexposure_gain``, clipped at 255;
    - NOISE: Gaussian noise of std ``noise_std``, drawn per tick.

    With ``sensor_noise_std`` > 0 every frame carries the sensor's own Gaussian noise, drawn
    per tick (a real camera never repeats a frame exactly; the renderer does, for a standing
    car); the faults act on that noisy frame.

    ``fault_deviation`` is the mean absolute difference, in gray levels, between ``image``
    and the clean frame of this tick (0 on ticks without a fault): how much the fault changes
    what the learner sees (a frame frozen a tick ago hardly does yet; docs/design.md §7).
    """

    def __init__(self, camera_config=None, seed=0, stream=0):
        super().__init__()
        self._config = camera_config or CameraConfig()
        self._shape = (self._config.height_px, self._config.width_px, 3)
        self._seed, self._stream = int(seed), int(stream)
        self._rgba = self.DeclareAbstractInputPort("rgba", AbstractValue.Make(ImageRgba8U()))
        self._fault_input = self.DeclareVectorInputPort("fault", FAULT_PORT_SIZE)
        # The FROZEN frame while a run of FROZEN ticks lasts, else None.
        self._frozen = self.DeclareAbstractState(AbstractValue.Make(None))
        self.DeclarePeriodicUnrestrictedUpdateEvent(TICK_S, 0.0, self._hold_frame)
        self.DeclareAbstractOutputPort(
            "image", lambda: AbstractValue.Make(np.zeros(self._shape, np.uint8)), self._calc)
        self.DeclareVectorOutputPort(
            "fault_present", 1, lambda context, out: out.SetAtIndex(0, self._fault(context)[1]))
        self.DeclareVectorOutputPort("fault_deviation", 1, self._calc_deviation)

    def _fault(self, context):
        """(code, present, rng) of this tick; rng continues the tick's draws."""
        rng = tick_rng(self._seed, self._stream, context.get_time())
        return (*fault_present(self._fault_input.Eval(context), rng), rng)

    def _calc(self, context, output):
        image = self._sensed(context)
        code, present, rng = self._fault(context)
        if present and code == CameraFault.FROZEN:
            frozen = context.get_abstract_state(self._frozen).get_value()
            image = image if frozen is None else frozen
        elif present and code in CAMERA_EFFECTS:
            image = CAMERA_EFFECTS[code](image, self._config, rng)
        elif present:
            raise ValueError(f"{self.get_name()}: unknown camera fault code {code}")
        output.set_value(image)

    def _calc_deviation(self, context, output):
        deviation = 0.0
        if self._fault(context)[1]:
            image = self.GetOutputPort("image").Eval(context)
            clean = self._sensed(context)
            deviation = float(np.abs(image.astype(np.int16) - clean).mean())
        output.SetAtIndex(0, deviation)

    def _hold_frame(self, context, state):
        code, present, _ = self._fault(context)
        frozen = state.get_mutable_abstract_state(self._frozen)
        if not (present and code == CameraFault.FROZEN):
            frozen.set_value(None)
        elif frozen.get_value() is None:
            frozen.set_value(self._sensed(context))

    def _sensed(self, context):
        """This tick's fault-free frame: the render with the sensor's own noise
        (CameraConfig.sensor_noise_std, drawn per tick from its own stream), which a FROZEN
        fault holds along with the picture."""
        image = self.clean_image(self._rgba.Eval(context))
        std = self._config.sensor_noise_std
        if std <= 0:
            return image
        rng = tick_rng(self._seed, self._stream, context.get_time(), SENSOR_NOISE)
        return np.clip(image + rng.normal(0.0, std, image.shape), 0, 255).round().astype(np.uint8)

    def clean_image(self, rgba):
        """The (H, W, 3) uint8 array of an ImageRgba8U, resized if needed."""
        data = rgba.data
        height, width = self._shape[:2]
        if data.ndim != 3 or data.shape[2] != 4 or data.shape[0] * width != data.shape[1] * height:
            raise ValueError(
                f"{self.get_name()}: expected an RGBA image with aspect {width}:{height} "
                f"(e.g. {height}x{width}x4), got shape {data.shape}")
        rgb = data[:, :, :3]
        if rgb.shape[:2] != (height, width):
            rgb = cv2.resize(rgb, (width, height), interpolation=cv2.INTER_AREA)
        return np.ascontiguousarray(rgb)
