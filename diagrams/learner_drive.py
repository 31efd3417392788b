"""One learner alone: a BnnPolicy reading its sensor drives the car.

    python diagrams/learner_drive.py --learner left [--models DIR] [--scenario left_after_4]
        [--laps 6] [--out runs/learner_drive]

The diagram of ``ebnn-drake drive --controller LEARNER``, built and simulated here in plain
view. ``--models`` defaults to the default shipped learners. Writes summary.json,
trajectory.png, variance.png, log.npz and replay.html.
"""

import argparse
import json
import time

import torch
from pydrake.geometry import StartMeshcat
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from ebnn_drake import builder as b
from ebnn_drake.config import LEARNERS, TICK_S, load_config
from ebnn_drake.learning.checkpoint import load_models
from ebnn_drake.learning.inference import INFERENCE_THREADS, set_threads
from ebnn_drake.results import finish
from ebnn_drake.simulation import time_limit
from ebnn_drake.weights import shipped_models


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--learner", choices=LEARNERS, default="gps")
    parser.add_argument("--models")
    parser.add_argument("--scenario", default="clean")
    parser.add_argument("--laps", type=int, default=3)
    parser.add_argument("--config")
    parser.add_argument("--out", default="runs/learner_drive")
    args = parser.parse_args()
    config = load_config(args.config)
    model = load_models(args.models or shipped_models(), [args.learner])[args.learner]

    set_threads(INFERENCE_THREADS)  # Torch threads for the inference in the loop.
    torch.manual_seed(config.seed)  # The dropout masks: a seeded run repeats.

    builder = DiagramBuilder()
    world = b.add_world(builder, config, args.scenario)   # plant, geometry, sensors, faults
    policy = b.add_policy(builder, world, args.learner, model)   # reads its own sensor
    b.connect_controller(builder, world, policy.GetOutputPort("control"))
    # 20 Hz logs of the policy's outputs; their image sink keeps both cameras rendering.
    logs = b.add_logs(builder, world, {"control": policy.GetOutputPort("control"),
                                       **b.policy_logs({args.learner: policy})})
    meshcat = StartMeshcat()
    visualizer = b.add_meshcat(builder, world, meshcat)
    diagram = builder.Build()

    simulator = Simulator(diagram)
    monitor, outcome = world.lap_monitor.make_monitor(simulator.get_mutable_context(), args.laps)
    simulator.set_monitor(monitor)  # Stops the run after the laps, or when the car leaves.
    visualizer.StartRecording(set_transforms_while_recording=False)
    simulator.AdvanceTo(TICK_S)  # The first tick compiles (numba) and warms VTK up: untimed.
    start = time.perf_counter()
    simulator.AdvanceTo(time_limit(world, args.laps))
    wall_s = time.perf_counter() - start
    visualizer.PublishRecording()

    summary = finish(args.out, logs, simulator, outcome, world, args.learner, args.laps, wall_s,
                     simulator.get_context().get_time() - TICK_S, meshcat)
    print(json.dumps({k: summary[k] for k in ("laps_completed", "crashed", "realtime_factor")}))


if __name__ == "__main__":
    main()
