"""VehicleGeometry: poses the car in SceneGraph and registers the track scenery."""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.geometry import (
    Box,
    Cylinder,
    FramePoseVector,
    GeometryFrame,
    GeometryInstance,
    IllustrationProperties,
    Mesh,
    PerceptionProperties,
    RenderLabel,
    Rgba,
)
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.systems.framework import LeafSystem

from ebnn_drake.config import TrackConfig, VehicleConfig
from ebnn_drake.dynamics import NUM_STATES
from ebnn_drake.track_mesh import track_assets, track_markers

CAR_COLOUR = (1.0, 0.35, 0.0, 1.0)     # Bright orange body.
WHEEL_COLOUR = (0.08, 0.08, 0.08, 1.0)
SCENERY_LABEL, CAR_LABEL = RenderLabel(1), RenderLabel(2)


class VehicleGeometry(LeafSystem):
    """Turns the plant state into the pose of the car frame C for SceneGraph.

    .. pydrake_system::

        name: VehicleGeometry
        input_ports:
        - state
        output_ports:
        - geometry_pose

    ``state`` is the 7-vector [p_x, p_y, yaw, roll, V_x, V_y, yaw_rate]. C sits on the ground
    under the centre of gravity (z = 0): x forward, y left, z up, rotated by yaw about world z
    and then by roll about its own x-axis. Camera mounts are given in C, so their heights are
    heights above the ground.

    The constructor registers a geometry source, the car frame, the car body (a box of the
    vehicle's length and width plus four wheels) and the anchored scenery (textured track and
    grass meshes, coloured markers), all with the illustration role. The scenery also has the
    perception role; the car has it only with ``car_perception=True``: its own cameras would
    otherwise see its body fill the bottom third of every frame (the paper crops its images to
    the scene in front of the car).
    """

    def __init__(self, scene_graph, track_config=None, vehicle_config=None,
                 car_perception=False):
        super().__init__()
        self._source_id = scene_graph.RegisterSource("vehicle_geometry")
        self._frame_id = scene_graph.RegisterFrame(
            self._source_id, GeometryFrame("car", frame_group_id=0))
        self._register_car(scene_graph, vehicle_config or VehicleConfig(), car_perception)
        self._register_scenery(scene_graph, track_config or TrackConfig())
        self._state = self.DeclareVectorInputPort("state", NUM_STATES)
        self.DeclareAbstractOutputPort(
            "geometry_pose", lambda: AbstractValue.Make(FramePoseVector()), self._calc_pose)

    @staticmethod
    def AddToBuilder(builder, state_port, scene_graph, track_config=None, vehicle_config=None,
                     car_perception=False):
        """Adds a VehicleGeometry, connects ``state_port`` (may be None: leave ``state``
        unconnected, to fix or export it) and feeds SceneGraph; returns the system."""
        system = builder.AddSystem(
            VehicleGeometry(scene_graph, track_config, vehicle_config, car_perception))
        system.set_name("vehicle_geometry")
        if state_port is not None:
            builder.Connect(state_port, system.GetInputPort("state"))
        builder.Connect(system.GetOutputPort("geometry_pose"),
                        scene_graph.get_source_pose_port(system.source_id()))
        return system

    def source_id(self):
        return self._source_id

    def car_frame_id(self):
        return self._frame_id

    @staticmethod
    def car_pose(state):
        """X_WC, the car frame's pose in the world, for a 7-vector state."""
        x, y, yaw, roll = (float(v) for v in state[:4])
        return RigidTransform(RollPitchYaw(roll, 0.0, yaw), [x, y, 0.0])

    def _calc_pose(self, context, output):
        state = self._state.Eval(context)
        output.get_mutable_value().set_value(self._frame_id, self.car_pose(state))

    def _register_car(self, scene_graph, v, perception):
        body_height = 0.15
        wheel_width = 0.08
        body_z = v.wheel_radius_m + 0.5 * body_height
        centre_x = 0.5 * (v.lf_m - v.lr_m)   # Body centred between the axles.
        parts = [("body", Box(v.length_m, v.width_m - 2 * wheel_width, body_height),
                  [centre_x, 0.0, body_z], CAR_COLOUR)]
        wheel_y = 0.5 * (v.width_m - wheel_width)
        for name, x in (("front", v.lf_m), ("rear", -v.lr_m)):
            for side, y in (("left", wheel_y), ("right", -wheel_y)):
                parts.append((f"wheel_{name}_{side}", Cylinder(v.wheel_radius_m, wheel_width),
                              [x, y, v.wheel_radius_m], WHEEL_COLOUR))
        wheel_rotation = RotationMatrix.MakeXRotation(np.pi / 2)
        for name, shape, position, rgba in parts:
            rotation = RotationMatrix() if name == "body" else wheel_rotation
            self._register(scene_graph, self._frame_id, name, shape,
                           RigidTransform(rotation, position), rgba, CAR_LABEL if perception
                           else None)

    def _register_scenery(self, scene_graph, track_config):
        world = scene_graph.world_frame_id()
        assets = track_assets(track_config)
        for name, path in (("track", assets.track_obj), ("ground", assets.ground_obj)):
            self._register(scene_graph, world, name, Mesh(str(path)), RigidTransform(), None,
                           SCENERY_LABEL)
        for i, m in enumerate(track_markers(track_config)):
            shape = (Box(m.size, m.size, m.height) if m.shape == "box"
                     else Cylinder(m.size, m.height))
            pose = RigidTransform(RotationMatrix.MakeZRotation(m.yaw), [m.x, m.y, 0.5 * m.height])
            self._register(scene_graph, world, f"marker_{i}", shape, pose, m.rgba, SCENERY_LABEL)

    def _register(self, scene_graph, frame_id, name, shape, pose, rgba, label):
        """Registers one geometry with the illustration role, and the perception role unless
        ``label`` is None; ``rgba`` None keeps the mesh's own material (its .mtl texture)."""
        instance = GeometryInstance(pose, shape, name)
        roles = [(IllustrationProperties(), instance.set_illustration_properties)]
        if label is not None:
            roles.append((PerceptionProperties(), instance.set_perception_properties))
            roles[-1][0].AddProperty("label", "id", label)
        for properties, assign in roles:
            if rgba is not None:
                properties.AddProperty("phong", "diffuse", Rgba(*rgba))
            assign(properties)
        if frame_id == scene_graph.world_frame_id():
            scene_graph.RegisterAnchoredGeometry(self._source_id, instance)
        else:
            scene_graph.RegisterGeometry(self._source_id, frame_id, instance)
