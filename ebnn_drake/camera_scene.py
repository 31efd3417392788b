"""A minimal camera diagram (track scenery, car geometry, left/right cameras) with the car pose as
an input: for camera views, tests and the render benchmark.

The diagram's ports: input ``state`` (the 7-vector plant state), inputs ``left_fault`` and
``right_fault`` ([code, probability]), outputs ``left_image`` and ``right_image``.
"""

import time

import numpy as np
from pydrake.systems.framework import DiagramBuilder

from ebnn_drake.builder import add_cameras, add_scene
from ebnn_drake.config import Config
from ebnn_drake.systems.camera_sensor import CAMERA_SIDES as SIDES
from ebnn_drake.track import OvalTrack


def build_camera_scene(config=None, supersample=1):
    """Returns the Diagram described in the module docstring."""
    config = config or Config()
    builder = DiagramBuilder()
    scene_graph, geometry = add_scene(builder, None, config)
    builder.ExportInput(geometry.GetInputPort("state"), "state")
    for side, camera in add_cameras(builder, scene_graph, geometry, config, supersample).items():
        builder.ExportInput(camera.GetInputPort("fault"), f"{side}_fault")
        builder.ExportOutput(camera.GetOutputPort("image"), f"{side}_image")
    return builder.Build()


def pose(diagram, context, state, faults=None):
    """Fixes the inputs: the car at ``state``, ``faults`` {side: [code, probability]}."""
    faults = faults or {}
    diagram.GetInputPort("state").FixValue(context, np.asarray(state, dtype=float))
    for side in SIDES:
        diagram.GetInputPort(f"{side}_fault").FixValue(context, faults.get(side, [0.0, 0.0]))


def render(diagram, context, state=None, faults=None):
    """{side: image} for the car at ``state`` with ``faults`` (see pose(); None: the inputs
    as they are fixed)."""
    if state is not None:
        pose(diagram, context, state, faults)
    return {side: diagram.GetOutputPort(f"{side}_image").Eval(context) for side in SIDES}


def measure_render_ms(n=200, config=None):
    """Per-frame render times (ms) of one camera, the car moving along the lap each frame (so
    every Eval renders anew). Returns a numpy array of n times."""
    config = config or Config()
    diagram = build_camera_scene(config)
    context = diagram.CreateDefaultContext()
    track = OvalTrack(config.track)
    diagram.GetInputPort("left_fault").FixValue(context, [0.0, 0.0])
    port = diagram.GetOutputPort("left_image")
    times = []
    for i in range(n + 1):
        s = i * track.lap_length / n
        x, y = track.point(s)
        diagram.GetInputPort("state").FixValue(
            context, [x, y, float(track.tangent_angle(s)), 0.0, 0.0, 0.0, 0.0])
        start = time.perf_counter()
        port.Eval(context)
        times.append(1e3 * (time.perf_counter() - start))
    return np.array(times[1:])  # The first frame includes the engine's warm-up.
