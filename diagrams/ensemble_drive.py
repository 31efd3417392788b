"""The paper's diagram: three BnnPolicy learners and the MinVarianceSelector driving the car.

    python diagrams/ensemble_drive.py [--models DIR] [--scenario paper] [--laps 17]
        [--selector min_variance|inverse_variance|hysteresis] [--out runs/ensemble_drive]

Builds the diagram of DESIGN.md §1 explicitly from the builder helpers (``ebnn-drake drive
--controller ensemble`` builds the same one). ``--models`` defaults to the shipped cpu-profile
learners. Writes summary.json (with usage per lap block), trajectory.png coloured by the
learner driving, variance.png, log.npz and replay.html.
"""

import argparse
import json

from pydrake.systems.framework import DiagramBuilder

from ebnn_drake import builder as b
from ebnn_drake.config import load_config
from ebnn_drake.run import LEARNERS, load_models, run_and_write
from ebnn_drake.systems.bnn_policy import OUTPUTS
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
    models = load_models(args.models or shipped_models(), LEARNERS)

    builder = DiagramBuilder()
    world = b.add_world(builder, config, args.scenario)   # plant, geometry, sensors, faults
    policies, selector = b.add_ensemble(builder, world, models,
                                        SelectorConfig(strategy=args.selector).validate())
    b.connect_controller(builder, world, selector.GetOutputPort("control"))
    logged = {"control": selector.GetOutputPort("control"),
              "selected": selector.GetOutputPort("selected"),
              **{f"{learner}_{name}": policy.GetOutputPort(name)
                 for learner, policy in policies.items() for name in OUTPUTS}}
    # Logs at 20 Hz (cameras render every tick), Meshcat, build, simulate, write results.
    summary = run_and_write(builder, world, logged, "ensemble", args.laps, args.out)
    print(json.dumps({k: summary[k] for k in ("laps_completed", "crashed", "usage")}))


if __name__ == "__main__":
    main()
