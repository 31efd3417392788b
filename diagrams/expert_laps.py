"""The MPC-DDP expert driving laps: the diagram of DESIGN.md §1 without the learners.

    python diagrams/expert_laps.py --laps 3 --out runs/expert_laps [--config FILE.yaml]

Builds the diagram explicitly from the builder helpers (``ebnn-drake drive --controller
expert`` builds the same one) and writes summary.json, trajectory.png, log.npz, replay.html.
"""

import argparse
import json

from pydrake.geometry import StartMeshcat
from pydrake.systems.framework import DiagramBuilder

from ebnn_drake import builder as b
from ebnn_drake.config import load_config
from ebnn_drake.run import finish, simulate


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
    control = expert.GetOutputPort("control")
    b.connect_controller(builder, world, control)
    logs = b.add_logs(builder, world, {"control": control})  # 20 Hz; cameras render each tick
    meshcat = StartMeshcat()
    b.add_meshcat(builder, world, meshcat)
    diagram = builder.Build()

    run = simulate(diagram, world, args.laps, meshcat=meshcat)
    summary = finish(args.out, logs, run, world, "expert", args.laps, meshcat)
    print(json.dumps({k: summary[k] for k in ("laps_completed", "crashed", "realtime_factor")}))


if __name__ == "__main__":
    main()
