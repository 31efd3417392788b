"""CameraSensor: one car-mounted camera (RgbdSensor → CameraImage) and its render engine."""

import numpy as np
from pydrake.geometry import (
    ClippingRange,
    ColorRenderCamera,
    DepthRange,
    DepthRenderCamera,
    LightParameter,
    MakeRenderEngineVtk,
    RenderCameraCore,
    RenderEngineVtkParams,
    Rgba,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.sensors import CameraInfo, RgbdSensor

from ebnn_drake.config import CameraConfig
from ebnn_drake.faults import STREAMS
from ebnn_drake.systems.camera_image import CameraImage

RENDERER_NAME = "vtk"
SKY_BLUE = np.array([0.53, 0.76, 0.95])
SIDE_SIGN = {"left": 1.0, "right": -1.0}
CAMERA_SIDES = tuple(SIDE_SIGN)


def add_render_engine(scene_graph, name=RENDERER_NAME):
    """Adds the RenderEngineVtk the cameras use, once: directional lights fixed in the world
    (the default camera-frame light renders flat ground black) and a sky-blue background."""
    if scene_graph.HasRenderer(name):
        return

    def light(direction, intensity, rgb):
        return LightParameter(type="directional", frame="world", direction=direction,
                              intensity=intensity, color=Rgba(*rgb, 1.0))
    # A high sun and a sky fill light the ground; three horizontal lights (which leave the
    # ground alone) light every vertical face of the markers about equally.
    lights = [light([0.3, 0.4, -1.0], 0.75, (1.0, 0.97, 0.9)),
              light([-1.0, -0.6, -0.5], 0.35, (0.85, 0.9, 1.0))]
    lights += [light([np.cos(a), np.sin(a), 0.0], 0.45, (1.0, 1.0, 1.0))
               for a in np.radians([30.0, 150.0, 270.0])]
    params = RenderEngineVtkParams(default_clear_color=SKY_BLUE, lights=lights)
    scene_graph.AddRenderer(name, MakeRenderEngineVtk(params))


def camera_mount(side, camera_config=None):
    """X_CB: the camera body frame B (x right, y down, z along the view) in the car frame C
    (x forward, y left, z up), ``lateral_offset_m`` to the given side, turned outward by
    ``yaw_outward_deg`` and pitched down by ``pitch_down_deg``."""
    c = camera_config or CameraConfig()
    # B's axes expressed in C: x_B = -y_C, y_B = -z_C, z_B = x_C; then pitch about y_C.
    R_CB = RotationMatrix(np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]))
    R_CB = (RotationMatrix.MakeZRotation(SIDE_SIGN[side] * np.radians(c.yaw_outward_deg))
            @ RotationMatrix.MakeYRotation(np.radians(c.pitch_down_deg)) @ R_CB)
    position = [c.forward_offset_m, SIDE_SIGN[side] * c.lateral_offset_m, c.height_m]
    return RigidTransform(R_CB, position)


class CameraSensor(Diagram):
    """A color camera on the car: RgbdSensor rendered by the "vtk" engine → CameraImage.

    .. pydrake_system::

        name: CameraSensor
        input_ports:
        - query_object
        - fault
        output_ports:
        - image
        - fault_present
        - fault_deviation

    ``query_object`` comes from SceneGraph, ``fault`` is [code, probability] (see CameraImage)
    and ``image`` is the (height_px, width_px, 3) uint8 array. The sensor renders at
    ``supersample`` times the output size and CameraImage area-averages it down. Its depth
    camera exists because RgbdSensor needs one; it is never rendered unless its port is
    evaluated.
    """

    def __init__(self, car_frame_id, side, camera_config=None, seed=0, supersample=1):
        super().__init__()
        if side not in SIDE_SIGN:
            raise ValueError(f"camera side must be 'left' or 'right', got {side!r}")
        c = camera_config or CameraConfig()
        core = RenderCameraCore(
            RENDERER_NAME,
            CameraInfo(c.width_px * supersample, c.height_px * supersample,
                       np.radians(c.fov_y_deg)),
            ClippingRange(0.05, 150.0), RigidTransform())
        builder = DiagramBuilder()
        sensor = builder.AddNamedSystem("rgbd_sensor", RgbdSensor(
            car_frame_id, camera_mount(side, c), ColorRenderCamera(core, False),
            DepthRenderCamera(core, DepthRange(0.1, 60.0))))
        image = builder.AddNamedSystem(
            "camera_image", CameraImage(c, seed=seed, stream=STREAMS[side]))
        builder.Connect(sensor.color_image_output_port(), image.GetInputPort("rgba"))
        builder.ExportInput(sensor.query_object_input_port(), "query_object")
        builder.ExportInput(image.GetInputPort("fault"), "fault")
        builder.ExportOutput(image.GetOutputPort("image"), "image")
        for name in ("fault_present", "fault_deviation"):
            builder.ExportOutput(image.GetOutputPort(name), name)
        builder.BuildInto(self)
        self.set_name(f"{side}_camera")
        self.side = side

    @staticmethod
    def AddToBuilder(builder, scene_graph, car_frame_id, side, camera_config=None, seed=0,
                     supersample=1):
        """Adds the render engine (once) and a CameraSensor fed by ``scene_graph``; the
        ``fault`` input is left for the caller to connect. Returns the sensor."""
        add_render_engine(scene_graph)
        sensor = builder.AddSystem(
            CameraSensor(car_frame_id, side, camera_config, seed, supersample))
        builder.Connect(scene_graph.get_query_output_port(), sensor.GetInputPort("query_object"))
        return sensor
