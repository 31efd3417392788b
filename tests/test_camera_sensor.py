"""CameraSensor in the camera scene: rendered images, pose dependence, left vs right, faults."""

import numpy as np
import pytest
from pydrake.geometry import SceneGraph

from ebnn_drake.camera_scene import build_camera_scene, measure_render_ms, render
from ebnn_drake.config import CameraConfig, Config, TrackConfig
from ebnn_drake.faults import CameraFault
from ebnn_drake.systems.camera_sensor import RENDERER_NAME, add_render_engine, camera_mount
from ebnn_drake.track import OvalTrack

BARS = [float(CameraFault.BARS), 1.0]


@pytest.fixture(scope="module")
def scene():
    diagram = build_camera_scene()
    return diagram, diagram.CreateDefaultContext()


def state_at(track, s, lateral=0.0):
    x, y = track.point(s, lateral)
    return [x, y, float(track.tangent_angle(s)), 0.0, 0.0, 0.0, 0.0]


def test_shape_dtype_and_lit(scene):
    images = render(*scene, state_at(OvalTrack(), 0.0))
    config = CameraConfig()
    for image in images.values():
        assert image.shape == (config.height_px, config.width_px, 3)
        assert image.dtype == np.uint8
        assert image.mean() > 40                               # Lit, not black.
        bottom, top = image[-16:].astype(float), image[:8].astype(float)
        assert bottom.std(axis=2).mean() < 8                   # Gray asphalt below...
        assert (top[..., 2] - top[..., 0]).mean() > 40         # ...blue sky above.


def test_left_and_right_differ(scene):
    images = render(*scene, state_at(OvalTrack(), 0.0))
    assert np.abs(images["left"].astype(int) - images["right"].astype(int)).mean() > 5


def test_images_change_with_pose(scene):
    track = OvalTrack()
    start, turn, offset = (render(*scene, state_at(track, s, e))["left"].astype(int)
                           for s, e in [(0.0, 0.0), (track.half_length + 5.0, 0.0), (0.0, 1.0)])
    assert np.abs(start - turn).mean() > 5
    assert np.abs(start - offset).mean() > 5


def test_bars_on_rendered_image(scene):
    faults = {"left": BARS}
    images = render(*scene, state_at(OvalTrack(), 0.0), faults)
    gray = CameraConfig().bar_gray
    assert np.all(images["left"] == gray, axis=(1, 2)).sum() >= 16
    assert not np.all(images["right"] == gray, axis=(1, 2)).any()


def test_other_track_renders():
    config = Config(track=TrackConfig(straight_length_m=30.0, radius_m=10.0, width_m=4.0))
    diagram = build_camera_scene(config)
    track = OvalTrack(config.track)
    image = render(diagram, diagram.CreateDefaultContext(), state_at(track, 40.0))["left"]
    assert image.mean() > 40


def test_mount_sides_and_pitch():
    config = CameraConfig()
    left, right = camera_mount("left", config), camera_mount("right", config)
    np.testing.assert_allclose(left.translation(), [config.forward_offset_m,
                                                    config.lateral_offset_m, config.height_m])
    assert right.translation()[1] == pytest.approx(-config.lateral_offset_m)
    view = left.rotation().matrix()[:, 2]                      # Camera z = viewing direction.
    assert view[2] == pytest.approx(-np.sin(np.radians(config.pitch_down_deg)))
    assert view[1] > 0 > right.rotation().matrix()[1, 2]       # Turned outward.


def test_render_engine_added_once():
    scene_graph = SceneGraph()
    add_render_engine(scene_graph)
    add_render_engine(scene_graph)
    assert scene_graph.RendererCount() == 1 and scene_graph.HasRenderer(RENDERER_NAME)


def test_measure_render_ms():
    times = measure_render_ms(n=5)
    assert times.shape == (5,) and np.all(times > 0)
