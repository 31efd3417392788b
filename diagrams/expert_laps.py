"""The MPC-DDP expert driving laps: the diagram of docs/design.md §1 without the learners.

    python diagrams/expert_laps.py --laps 3 --out runs/expert_laps [--config FILE.yaml]

The diagram of ``ebnn-drake drive --controller expert``, built and simulated here in plain
view. Writes summary.json, trajectory.png, log.npz and replay.html.
"""

import argparse
import json
import time

from pydrake.geometry import StartMeshcat
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from ebnn_drake import builder as b
from ebnn_drake.config import TICK_S, load_config
from ebnn_drake.results import finish
from ebnn_drake.simulation import time_limit


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--laps", type=int, default=3)
    parser.add_argument("--scenario", default="clean")
    parser.add_argument("--config")
    parser.add_argument("--out", default="runs/expert_laps")
    args = parser.parse_args()
    config = load_config(args.config)

    builder = DiagramBuilder()
    world = b.add_world(builder, config, args.scenario)   # plant, geometry, sensors, faults
    expert = b.add_expert(builder, world)                 # reads the clean state
    b.connect_controller(builder, world, expert.GetOutputPort("control"))
    # 20 Hz logs; their image sink keeps both cameras rendering every tick.
    logs = b.add_logs(builder, world, {"control": expert.GetOutputPort("control")})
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

    summary = finish(args.out, logs, simulator, outcome, world, "expert", args.laps, wall_s,
                     simulator.get_context().get_time() - TICK_S, meshcat)
    print(json.dumps({k: summary[k] for k in ("laps_completed", "crashed", "realtime_factor")}))


if __name__ == "__main__":
    main()
