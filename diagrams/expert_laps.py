"""The MPC-DDP expert driving laps: the diagram of DESIGN.md §1 without the learners.

    python diagrams/expert_laps.py --laps 3 --out runs/expert_laps [--config FILE.yaml]

Builds the diagram explicitly from the builder helpers (``ebnn-drake drive --controller
expert`` builds the same one) and writes summary.json, trajectory.png, log.npz, replay.html.
"""

import argparse
import json

from pydrake.systems.framework import DiagramBuilder

from ebnn_drake import builder as b
from ebnn_drake.config import load_config
from ebnn_drake.run import run_and_write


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
    logged = {"control": expert.GetOutputPort("control")}
    b.connect_controller(builder, world, logged["control"])
    # Logs at 20 Hz (cameras render every tick), Meshcat, build, simulate, write results.
    summary = run_and_write(builder, world, logged, "expert", args.laps, args.out)
    print(json.dumps({k: summary[k] for k in ("laps_completed", "crashed", "realtime_factor")}))


if __name__ == "__main__":
    main()
