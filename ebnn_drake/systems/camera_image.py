"""CameraImage: a rendered RGBA frame → the policy's RGB array, with injected camera faults."""

import cv2
import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem
from pydrake.systems.sensors import ImageRgba8U

from ebnn_drake.config import CameraConfig
from ebnn_drake.fault_effects import add_bars
from ebnn_drake.faults import FAULT_PORT_SIZE, CameraFault, fault_present, tick_rng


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

    ``rgba`` is an ImageRgba8U (RgbdSensor's ``color_image``) with the output's aspect ratio;
    a different size is resized with cv2.INTER_AREA (so rendering larger anti-aliases). The
    output ``image`` is an abstract value holding a uint8 numpy array of shape
    (height_px, width_px, 3); treat it as read-only.

    ``fault`` is [code, probability] (ebnn_drake.faults). CameraFault.BARS overlays gray rows
    (period, thickness, gray from CameraConfig) at a phase drawn per tick; CameraFault.BLACKOUT
    outputs zeros. Each is present on a 20 Hz tick with the given probability, drawn from
    ``tick_rng(seed, stream, t)``, so re-evaluating within a tick gives the same image.
    ``fault_present`` is 1.0 on the ticks where the fault was applied.
    """

    def __init__(self, camera_config=None, seed=0, stream=0):
        super().__init__()
        self._config = camera_config or CameraConfig()
        self._shape = (self._config.height_px, self._config.width_px, 3)
        self._seed, self._stream = int(seed), int(stream)
        self._rgba = self.DeclareAbstractInputPort("rgba", AbstractValue.Make(ImageRgba8U()))
        self._fault_input = self.DeclareVectorInputPort("fault", FAULT_PORT_SIZE)
        self.DeclareAbstractOutputPort(
            "image", lambda: AbstractValue.Make(np.zeros(self._shape, np.uint8)), self._calc)
        self.DeclareVectorOutputPort(
            "fault_present", 1, lambda context, out: out.SetAtIndex(0, self._fault(context)[1]))

    def _fault(self, context):
        """(code, present, rng) of this tick; rng continues the tick's draws."""
        rng = tick_rng(self._seed, self._stream, context.get_time())
        return (*fault_present(self._fault_input.Eval(context), rng), rng)

    def _calc(self, context, output):
        image = self.clean_image(self._rgba.Eval(context))
        code, present, rng = self._fault(context)
        if present and code == CameraFault.BARS:
            image = add_bars(image, self._config, rng.integers(self._config.bar_period_px))
        elif present and code == CameraFault.BLACKOUT:
            image = np.zeros_like(image)
        elif present:
            raise ValueError(f"{self.get_name()}: unknown camera fault code {code}")
        output.set_value(image)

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
