"""The ``ebnn-drake`` command line."""

import argparse
import json
import os
import sys

from ebnn_drake.config import INFERENCE_RUNTIMES, LEARNERS, ConfigError, MonitorConfig, load_config
from ebnn_drake.faults import ScenarioError
from ebnn_drake.learning.checkpoint import CheckpointError
from ebnn_drake.learning.dataset import DatasetError
from ebnn_drake.simulation import DriveError


def _drive(args):
    from ebnn_drake.run import drive
    from ebnn_drake.systems.min_variance_selector import SelectorConfig

    overrides = {"inference": args.inference} if args.inference else {}
    if args.density_variance:
        overrides["density_variance"] = args.density_variance == "on"
    config = load_config(args.config, **overrides)
    try:
        selector = SelectorConfig(strategy=args.selector, fail_safe=args.fail_safe,
                                  stop_steering=args.stop_steering,
                                  density_gate=args.density_gate == "on",
                                  cross_check_sigmas=args.cross_check,
                                  monitors=MonitorConfig(
                                      enabled=args.monitors == "on",
                                      departure_fraction=MonitorConfig().departure_fraction
                                      if args.departure_monitor == "on" else 0.0)
                                  ).validate()
    except ValueError as e:
        raise ConfigError(str(e)) from None
    models = args.models
    if args.controller in (*LEARNERS, "ensemble"):
        from ebnn_drake.weights import models_directory
        models = models_directory(models)
    summary = drive(config, args.controller, args.laps, args.scenario, args.out,
                    models_dir=models, selector_config=selector, live=args.meshcat,
                    replay=not args.no_replay)
    keys = ("laps_completed", "crashed", "mean_speed_mps", "rms_lateral_error_m",
            "realtime_factor")
    print(json.dumps({k: summary[k] for k in keys}))
    print(f"wrote {args.out}/summary.json, trajectory.png, log.npz"
          + ("" if args.no_replay else ", replay.html"))
    return 1 if summary["crashed"] else 0


def _collect(args):
    import time

    from ebnn_drake.collect import collect
    start = time.perf_counter()
    manifest = collect(load_config(args.config), args.laps, args.out, args.laps_per_shard,
                       args.scenario, args.recovery_std, args.workers,
                       random_start=args.random_start, start_offset=args.start_offset,
                       random_track=args.random_track or ())
    frames = sum(s["frames"] for s in manifest["shards"])
    print(json.dumps({"episodes": len(manifest["shards"]), "frames": frames,
                      "wall_time_s": round(time.perf_counter() - start, 1)}))
    print(f"wrote {args.out}/manifest.json and {len(manifest['shards'])} shards")
    return 0


def _train(args):
    from pathlib import Path

    from ebnn_drake.learning.inference import torch_device
    from ebnn_drake.learning.train import LEARNER_DEFAULTS, train
    try:
        torch_device(args.device)
    except (ValueError, RuntimeError) as e:  # RuntimeError: torch's own, for a bad name.
        raise ConfigError(str(e)) from None
    learners = LEARNERS if args.learner == "all" else (args.learner,)
    for learner in learners:
        options = dict(LEARNER_DEFAULTS[learner])
        if args.epochs:
            options["epochs"] = args.epochs
        out = Path(args.out) / learner if args.learner == "all" else Path(args.out)
        metrics = train(args.data, learner, args.profile, out, seed=args.seed,
                        device=args.device, readings=args.readings, **options)
        ratio = metrics["variance_ratio"]["ratio"]
        print(json.dumps({"learner": learner, "val_rmse": metrics["val_rmse"],
                          "variance_ratio": ratio, "epochs": metrics["epochs"],
                          "wall_time_s": round(metrics["wall_time_s"], 1)}))
        print(f"wrote {out}/checkpoint.pt, metrics.json, calibration.json, loss.png")
    return 0


def _calibrate(args):
    from ebnn_drake.learning.calibration import calibrate
    learners = LEARNERS if args.learner == "all" else (args.learner,)
    records = calibrate(args.models, args.data, learners)
    print(json.dumps({n: r["fail_safe_variance"] for n, r in records.items()}))
    print(f"wrote calibration.json and density.npz for {', '.join(records)} in {args.models}")
    return 0


def _sensitivity(args):
    from ebnn_drake.files import write_json
    from ebnn_drake.learning.calibration import sensitivity
    from ebnn_drake.weights import models_directory

    models_dir = models_directory(args.models)
    learners = LEARNERS if args.learner == "all" else (args.learner,)
    severity = load_config(args.config) if args.config else None
    result = sensitivity(models_dir, args.data, learners, args.laps, severity=severity)
    lines = [("| learner | fault | frames | AUROC variance | AUROC epistemic | AUROC aleatoric "
              "| AUROC density | AUROC variance with density | median variance ratio | median "
              "density ratio | median ratio of the variance with density |"),
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    nan = float("nan")  # The density's columns for a learner without one.
    for learner, faults in result.items():
        for fault, e in faults.items():
            a, r = e["auroc"], e["median_ratio"]
            lines.append(f"| {learner} | {fault} | {e['frames']} | {a['variance']:.3f} | "
                         f"{a['epistemic']:.3f} | {a['aleatoric']:.3f} | "
                         f"{a.get('density', nan):.3f} | "
                         f"{a.get('variance_with_density', nan):.3f} | {r['variance']:.3g} | "
                         f"{r.get('density', nan):.3g} | "
                         f"{r.get('variance_with_density', nan):.3g} |")
    print("\n".join(lines))
    if args.out:
        write_json(args.out, {"models": str(models_dir), "data": str(args.data), **result})
        print(f"wrote {args.out}")
    return 0


def _reproduce(args):
    from ebnn_drake.reproduce import reproduce
    from ebnn_drake.study import load_study_config
    study = load_study_config(args.study)
    study.profile = args.profile
    if args.experiments:
        study.experiments = args.experiments
    _study(args.out, reproduce(args.out, study, load_config(args.config), args.models,
                               workers=args.workers))
    return 0


def _demo(args):
    from ebnn_drake.reproduce import reproduce
    from ebnn_drake.study import StudyConfig
    from ebnn_drake.weights import shipped_models
    study = StudyConfig(experiments=[4], ensemble_trials=1)
    _study(args.out, reproduce(args.out, study, load_config(args.config), shipped_models(),
                               workers=args.workers))
    return 0


def _study(out, results):
    print(json.dumps({name: e["pass"] for name, e in results["experiments"].items()}))
    if "4" in results["experiments"]:
        drops = results["experiments"]["4"]["usage_drops"]
        print("experiment 4, Table I's drops: " + "; ".join(
            f"{k} {d['verdict']}" for k, d in drops.items()))
    print(f"wrote {out}/report.md, results.json and the runs under {out}/runs "
          f"(replay: {out}/runs/ensemble_paper_0/replay.html)")


def _campaign(args):
    from ebnn_drake.campaign import load_spec, run_campaign
    campaign = run_campaign(load_spec(args.spec), args.out, args.address, args.workers,
                            run=not args.report_only)
    print(json.dumps({"tasks": campaign["tasks"], "wall_time_s": campaign["wall_time_s"]}))
    print(f"wrote {args.out}/campaign.md and campaign.json")
    return 1 if campaign["errors"] else 0


def _bench(args):
    from ebnn_drake.bench import run_benchmark, run_ensemble_benchmark
    config = load_config(args.config)
    if args.ensemble:
        from ebnn_drake.weights import models_directory
        result = run_ensemble_benchmark(config, models_directory(args.models), args.quick)
    else:
        result = run_benchmark(config, quick=args.quick)
    print(json.dumps(result, indent=2))
    return 0


def _positive_int(text):
    value = int(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {text}")
    return value


def make_parser():
    parser = argparse.ArgumentParser(prog="ebnn-drake", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)

    drive = commands.add_parser("drive", help="drive laps with a controller and write results")
    drive.add_argument("--controller", default="expert",
                       help="expert, gps, left, right or ensemble")
    drive.add_argument("--models", help="trained learners (ebnn-drake train --out DIR), or "
                                        "shipped/NAME, a shipped set such as "
                                        "shipped/cpu_ovals (default: the shipped ones)")
    drive.add_argument("--selector", default="min_variance",
                       help="ensemble rule: min_variance, inverse_variance or hysteresis")
    drive.add_argument("--fail-safe", default="calibrated",
                       help="ensemble stop when no learner is below its threshold: calibrated "
                            "(the learners' calibration.json) or off")
    drive.add_argument("--stop-steering", choices=("track", "hold"), default="track",
                       help="how the ensemble's fail-safe stop steers: along the track (from "
                            "the GPS monitor's estimate, or with --monitors off from the state "
                            "dead-reckoned from the last trusted GPS fix), or holding the last "
                            "command")
    from ebnn_drake.systems.min_variance_selector import SelectorConfig

    on_off = lambda flag: "on" if flag else "off"
    drive.add_argument("--density-gate", choices=("on", "off"),
                       default=on_off(SelectorConfig().density_gate),
                       help="ensemble passes over a learner whose observation is out of its "
                            "training distribution (its density.npz, see README)")
    drive.add_argument("--density-variance", choices=("on", "off"),
                       help="each learner adds its density's out-of-distribution variance "
                            "to its own (default: the config's density_variance, on)")
    drive.add_argument("--monitors", choices=("on", "off"),
                       default=on_off(MonitorConfig().enabled),
                       help="ensemble passes over a learner whose sensor stream its monitor "
                            "flags (a stale, lost or jumping GPS fix; a frame that stopped)")
    drive.add_argument("--departure-monitor", choices=("on", "off"),
                       default=on_off(MonitorConfig().departure_fraction > 0),
                       help="with --monitors on: the fail-safe stop takes the car when the "
                            "GPS monitor's estimate of it is about to leave the track, or is "
                            "too fast to brake for a turn ahead")
    drive.add_argument("--cross-check", type=float, metavar="SIGMAS",
                       default=SelectorConfig().cross_check_sigmas,
                       help="ensemble passes over a learner whose mean is more than SIGMAS "
                            "standard deviations from each of the others, where those agree "
                            "(LearnerCrossCheck; 0: off)")
    drive.add_argument("--laps", type=_positive_int, default=10)
    drive.add_argument("--scenario", default="clean",
                       help="a built-in scenario name (clean, paper, gps_after_4, ...) or a YAML")
    drive.add_argument("--config", help="YAML config (see README); unknown keys are an error")
    drive.add_argument("--inference", choices=INFERENCE_RUNTIMES,
                       help="the learners' MC inference runtime (default: the config's, onnx)")
    drive.add_argument("--out", default="runs/drive")
    drive.add_argument("--meshcat", action="store_true",
                       help="watch live in Meshcat (paced at real time)")
    drive.add_argument("--no-replay", action="store_true", help="skip replay.html")
    drive.set_defaults(run=_drive)

    collect = commands.add_parser("collect", help="record expert demonstrations (resumable)")
    collect.add_argument("--laps", type=_positive_int, default=100)
    collect.add_argument("--out", default="runs/data")
    collect.add_argument("--config")
    collect.add_argument("--scenario", default="clean")
    collect.add_argument("--laps-per-shard", type=_positive_int, default=5)
    collect.add_argument("--recovery-std", type=float, default=0.0,
                         help="steering noise on the executed action in odd episodes "
                              "(DART-style recovery data; labels stay the expert's)")
    collect.add_argument("--random-start", action="store_true",
                         help="start each episode at a seeded random place on the lap "
                              "(not the start line; what reproduce does)")
    collect.add_argument("--start-offset", type=float, nargs=2, default=(0.0, 0.0),
                         metavar=("METRES", "RADIANS"),
                         help="start each episode off the centre line and turned, uniformly "
                              "within +-these (standing starts as after a fail-safe stop)")
    collect.add_argument("--random-track", type=float, nargs=6,
                         metavar=("S_MIN", "S_MAX", "R_MIN", "R_MAX", "W_MIN", "W_MAX"),
                         help="drive each episode on its own oval: straight length, radius "
                              "and width (m) drawn uniformly within these bounds")
    collect.add_argument("--workers", type=_positive_int, default=1,
                         help="parallel collection processes (slower than one on 2 cores)")
    collect.set_defaults(run=_collect)

    train = commands.add_parser("train", help="train learners on a dataset (resumable)")
    train.add_argument("--data", required=True, help="a dataset from `ebnn-drake collect`")
    train.add_argument("--learner", choices=(*LEARNERS, "all"), default="all")
    train.add_argument("--profile", choices=("cpu", "paper"), default="cpu")
    train.add_argument("--out", default="runs/models",
                       help="output directory (with --learner all: one subdirectory each)")
    train.add_argument("--epochs", type=_positive_int,
                       help="default per learner: gps 150, left 15, right 15")
    train.add_argument("--seed", type=int, default=0)
    train.add_argument("--readings", type=_positive_int, default=1,
                       help="temporal context: how many of its sensor's last readings a "
                            "learner reads at once (1, the paper's: this tick's only)")
    train.add_argument("--device", default="cpu",
                       help="where the training steps run: cpu (default), cuda, cuda:N")
    train.set_defaults(run=_train)

    calibrate = commands.add_parser(
        "calibrate", help="fail-safe thresholds and feature densities of trained learners from clean laps")
    calibrate.add_argument("--models", required=True, help="directory with <learner>/checkpoint.pt")
    calibrate.add_argument("--data", required=True, help="the dataset they were trained on")
    calibrate.add_argument("--learner", choices=(*LEARNERS, "all"), default="all")
    calibrate.set_defaults(run=_calibrate)

    sensitivity = commands.add_parser(
        "sensitivity", help="how each learner's variance sees every fault type, offline on "
                            "held-out frames (AUROC, fault/clean ratio)")
    sensitivity.add_argument("--models", help="learners, or shipped/NAME (default: the "
                                              "shipped ones)")
    sensitivity.add_argument("--data", required=True, help="the dataset they were trained on")
    sensitivity.add_argument("--learner", choices=(*LEARNERS, "all"), default="all")
    sensitivity.add_argument("--laps", type=_positive_int, default=2,
                             help="held-out laps to use (about 270 frames each)")
    sensitivity.add_argument("--config", help="a run config YAML whose gps and cameras "
                                              "severities the faults take (default: the "
                                              "dataset's)")
    sensitivity.add_argument("--out", help="also write the numbers to this JSON file")
    sensitivity.set_defaults(run=_sensitivity)

    reproduce = commands.add_parser(
        "reproduce", help="the paper's study from nothing: collect, train, 4 experiments, report")
    reproduce.add_argument("--profile", choices=("cpu", "paper"), default="cpu")
    reproduce.add_argument("--out", default="runs/reproduce")
    reproduce.add_argument("--config", help="run YAML config (track, vehicle, ...)")
    reproduce.add_argument("--study", help="YAML overrides of study.StudyConfig")
    reproduce.add_argument("--models", help="drive these learners; skip collect and train")
    reproduce.add_argument("--experiments", type=int, nargs="+", choices=(1, 2, 3, 4))
    reproduce.add_argument("--workers", type=_positive_int, default=os.cpu_count() or 1,
                           help="processes the experiments' drives run in (default: the cores)")
    reproduce.set_defaults(run=_reproduce)

    demo = commands.add_parser(
        "demo", help="the shipped learners drive the paper's 17-lap schedule; writes a report")
    demo.add_argument("--out", default="runs/demo")
    demo.add_argument("--config", help="run YAML config")
    demo.add_argument("--workers", type=_positive_int, default=os.cpu_count() or 1,
                      help="processes the trials run in (default: the cores)")
    demo.set_defaults(run=_demo)

    campaign = commands.add_parser(
        "campaign", help="grids of trainings and drives as Ray tasks, with metrics and CIs")
    campaign.add_argument("--spec", required=True,
                          help="a spec YAML (see campaign.CampaignSpec) or a shipped one: "
                               "paper, ablations")
    campaign.add_argument("--out", required=True, help="results directory (resumable)")
    campaign.add_argument("--address", help="an existing Ray cluster (e.g. 10.0.0.1:6379); "
                                            "default: a local Ray started and stopped here")
    campaign.add_argument("--workers", type=_positive_int,
                          help="CPUs of the local Ray (default: all cores)")
    campaign.add_argument("--report-only", action="store_true",
                          help="write the report of the tasks done so far; run nothing")
    campaign.set_defaults(run=_campaign)

    bench = commands.add_parser("bench", help="print timing benchmarks as JSON")
    bench.add_argument("--config")
    bench.add_argument("--quick", action="store_true", help="fewer samples")
    bench.add_argument("--ensemble", action="store_true",
                       help="the ensemble's tick latency, GFLOP/s and closed-loop realtime factor")
    bench.add_argument("--models", help="with --ensemble: learners, or shipped/NAME (default: "
                                        "the shipped ones)")
    bench.set_defaults(run=_bench)
    return parser


def main(argv=None):
    args = make_parser().parse_args(argv)
    try:
        return args.run(args)
    except (ConfigError, ScenarioError, DatasetError, CheckpointError) as e:
        print(f"ebnn-drake: error: {e}", file=sys.stderr)
        return 2
    except DriveError as e:
        print(f"ebnn-drake: run stopped: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("ebnn-drake: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
