"""The paper's diagram: three BnnPolicy learners and the MinVarianceSelector driving the car.

    python diagrams/ensemble_drive.py [--models DIR] [--scenario paper] [--laps 17]
        [--selector min_variance|inverse_variance|hysteresis] [--out runs/ensemble_drive]

The diagram of docs/design.md §1 (``ebnn-drake drive --controller ensemble`` builds the same),
built and simulated here in plain view. ``--models`` defaults to the default shipped
learners. Writes summary.json (with usage per lap block), trajectory.png coloured by the
learner driving, variance.png, log.npz and replay.html.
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
from ebnn_drake.systems.min_variance_selector import SelectorConfig
from ebnn_drake.weights import shipped_models


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models")
    parser.add_argument("--scenario", default="paper")
    parser.add_argument("--laps", type=int, default=17)
    parser.add_argument("--selector", default="min_variance")
    parser.add_argument("--config")
    parser.add_argument("--out", default="runs/ensemble_drive")
    args = parser.parse_args()
    config = load_config(args.config)
    models_dir = args.models or shipped_models()
    models = load_models(models_dir, LEARNERS)
    selector_config = SelectorConfig(strategy=args.selector).validate()

    set_threads(INFERENCE_THREADS)  # Torch threads for the inference in the loop.
    torch.manual_seed(config.seed)  # The dropout masks: a seeded run repeats.

    builder = DiagramBuilder()
    world = b.add_world(builder, config, args.scenario)   # plant, geometry, sensors, faults
    ensemble = b.add_ensemble(  # a policy per sensor, the selector, the fail-safe steering
        builder, world, models, selector_config,
        calibrated=b.calibrated_thresholds(models_dir, selector_config))
    b.connect_controller(builder, world, ensemble.control)
    # 20 Hz logs of the selection and every policy; their image sink keeps the cameras rendering.
    logs = b.add_logs(builder, world, {"control": ensemble.control,
                                       "selected": ensemble.selector.GetOutputPort("selected"),
                                       **b.policy_logs(ensemble.policies)})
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

    summary = finish(args.out, logs, simulator, outcome, world, "ensemble", args.laps, wall_s,
                     simulator.get_context().get_time() - TICK_S, meshcat)
    print(json.dumps({k: summary[k] for k in ("laps_completed", "crashed", "usage")}))


if __name__ == "__main__":
    main()
