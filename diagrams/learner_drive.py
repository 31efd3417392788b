"""One learner alone: a BnnPolicy reading its sensor drives the car.

    python diagrams/learner_drive.py --learner left [--models DIR] [--scenario left_after_4]
        [--laps 6] [--out runs/learner_drive]

Builds the diagram explicitly from the builder helpers (``ebnn-drake drive --controller
LEARNER`` builds the same one). ``--models`` defaults to the shipped cpu-profile learners.
"""

import argparse
import json

from pydrake.systems.framework import DiagramBuilder

from ebnn_drake import builder as b
from ebnn_drake.config import load_config
from ebnn_drake.run import LEARNERS, load_models, run_and_write
from ebnn_drake.systems.bnn_policy import OUTPUTS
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

    builder = DiagramBuilder()
    world = b.add_world(builder, config, args.scenario)
    policy = b.add_policy(builder, world, args.learner, model)   # reads its own sensor
    b.connect_controller(builder, world, policy.GetOutputPort("u"))
    logged = {"control": policy.GetOutputPort("u"),
              **{f"{args.learner}_{name}": policy.GetOutputPort(name) for name in OUTPUTS}}
    # Logs at 20 Hz (cameras render every tick), Meshcat, build, simulate, write results.
    summary = run_and_write(builder, world, logged, args.learner, args.laps, args.out)
    print(json.dumps({k: summary[k] for k in ("laps_completed", "crashed", "realtime_factor")}))


if __name__ == "__main__":
    main()
