"""VehicleGeometry: the car frame pose follows the state; track assets and markers."""

import numpy as np
import pytest
from pydrake.geometry import Role, SceneGraph
from pydrake.math import RollPitchYaw
from pydrake.systems.framework import DiagramBuilder

from ebnn_drake.config import TrackConfig
from ebnn_drake.systems.vehicle_geometry import VehicleGeometry
from ebnn_drake.track import OvalTrack
from ebnn_drake.track_mesh import track_assets, track_markers

OTHER = TrackConfig(straight_length_m=22.0, radius_m=9.0, width_m=2.5)


@pytest.fixture(scope="module")
def system():
    builder = DiagramBuilder()
    scene_graph = builder.AddSystem(SceneGraph())
    geometry = VehicleGeometry.AddToBuilder(builder, None, scene_graph)
    builder.Build()
    return geometry, scene_graph


def test_pose_matches_state(system):
    geometry, _ = system
    context = geometry.CreateDefaultContext()
    state = [1.5, -2.0, 2.5, 0.04, 3.0, 0.1, 0.2]
    geometry.GetInputPort("state").FixValue(context, state)
    X_WC = geometry.GetOutputPort("geometry_pose").Eval(context).value(geometry.car_frame_id())
    np.testing.assert_allclose(X_WC.translation(), [1.5, -2.0, 0.0])
    rpy = RollPitchYaw(X_WC.rotation())
    np.testing.assert_allclose([rpy.roll_angle(), rpy.pitch_angle(), rpy.yaw_angle()],
                               [0.04, 0.0, 2.5], atol=1e-12)


def test_registered_geometry(system):
    geometry, scene_graph = system
    inspector = scene_graph.model_inspector()
    car = inspector.GetGeometries(geometry.car_frame_id(), Role.kIllustration)
    assert len(car) == 5                                       # Body and four wheels.
    assert not inspector.GetGeometries(geometry.car_frame_id(), Role.kPerception)
    world = inspector.GetGeometries(scene_graph.world_frame_id(), Role.kPerception)
    assert len(world) == 2 + len(track_markers())


def test_assets_written_once_with_normals_uvs_texture(tmp_path):
    assets = track_assets(OTHER, root=tmp_path)
    assert track_assets(OTHER, root=tmp_path) == assets
    assert len(list(tmp_path.iterdir())) == 1                  # No staging leftovers.
    for obj in (assets.track_obj, assets.ground_obj):
        text = obj.read_text()
        assert "\nvn " in text and "\nvt " in text and "mtllib" in text
        mtl = obj.with_suffix(".mtl").read_text()
        texture = mtl.split("map_Kd")[1].split()[0]
        assert (obj.parent / texture).is_file()


def test_track_mesh_follows_track(tmp_path):
    track = OvalTrack(OTHER)
    text = track_assets(OTHER, root=tmp_path).track_obj.read_text()
    xyz = np.array([line.split()[1:] for line in text.splitlines() if line.startswith("v ")],
                   dtype=float)
    lateral = track.project(xyz[:, :2])[1]
    np.testing.assert_allclose(np.abs(lateral), track.half_width, atol=1e-4)


@pytest.mark.parametrize("config", [TrackConfig(), OTHER])
def test_markers_stand_off_the_track(config):
    track, markers = OvalTrack(config), track_markers(config)
    assert len(markers) >= 6
    xy = np.array([[m.x, m.y] for m in markers])
    s, lateral, _ = track.project(xy)
    assert np.all(np.abs(lateral) - track.half_width > 0.4)
    assert np.diff(np.sort(s)).std() > 0.5                     # Irregular spacing.
