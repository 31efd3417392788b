"""The whole study of the paper from nothing: collect → train → the four experiments → report.

``reproduce()`` is ``ebnn-drake reproduce``; ``ebnn-drake demo`` runs its last experiment only,
with the shipped weights. Every stage writes into its own directory under ``out_dir`` and is
skipped when its results are already there, so an interrupted study resumes where it stopped
(collection and training resume inside a stage too). What runs and what passes is
``study``; the report is ``study_report``.
"""

import dataclasses
import time
from pathlib import Path

from tqdm import tqdm

from ebnn_drake.collect import collect
from ebnn_drake.config import LEARNERS, Config, ConfigError
from ebnn_drake.files import read_json, write_json
from ebnn_drake.learning.train import LEARNER_DEFAULTS, train
from ebnn_drake.parallel import in_parallel
from ebnn_drake.run import drive
from ebnn_drake.study import StudyConfig, evaluate, planned_runs
from ebnn_drake.study_report import write_report
from ebnn_drake.systems.min_variance_selector import SelectorConfig


def reproduce(out_dir, study=None, config=None, models_dir=None, progress=True, workers=1):
    """Runs (or resumes) the study into ``out_dir``; returns the results dict also written to
    ``results.json`` beside ``report.md``. With ``models_dir`` the collect and train stages are
    skipped and those learners drive. The experiments' drives run in ``workers`` processes
    (parallel.in_parallel); each drive is seeded by its run, so the results do not depend on it."""
    study = study or StudyConfig()
    config = config or Config()
    try:
        selector = SelectorConfig(strategy=study.selector).validate()
    except ValueError as e:
        raise ConfigError(f"study selector: {e}") from None
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    timings = read_json(out / "timings.json") or {}
    if models_dir is None:
        models_dir = out / "models"
        started = time.perf_counter()
        collect(config, study.collect_laps, out / "data", study.laps_per_shard,
                recovery_std=study.recovery_std, progress=progress,
                random_start=study.random_start, start_offset=tuple(study.start_offset),
                random_track=study.random_track)
        timings.setdefault("collect_s", time.perf_counter() - started)
        for learner in LEARNERS:
            started = time.perf_counter()
            metrics_path = models_dir / learner / "metrics.json"
            done = (read_json(metrics_path) or {}).get("epochs") == study.epochs[learner]
            if not done:
                options = LEARNER_DEFAULTS[learner] | {"epochs": study.epochs[learner]}
                train(out / "data", learner, study.profile, models_dir / learner,
                      seed=study.train_seed, progress=progress, **options)
                timings[f"train_{learner}_s"] = time.perf_counter() - started
            write_json(out / "timings.json", timings)
    runs = planned_runs(study)
    todo = [run for run in runs if not (out / "runs" / run.name / "summary.json").exists()]
    # Longest first (laps, the ensemble's three learners counting three times), so that the
    # workers do not end on one long drive each (in order of experiment, the last 3 of a
    # 38-drive study took 5 of its 14 minutes).
    todo.sort(key=lambda run: -run.laps * (3 if run.controller == "ensemble" else 1))
    calls = [{"config": dataclasses.replace(config, seed=config.seed + run.seed),
              "controller": run.controller, "laps": run.laps, "scenario": run.scenario,
              "out_dir": out / "runs" / run.name, "models_dir": models_dir,
              "selector_config": selector, "progress": progress and workers == 1,
              "replay": run.replay} for run in todo]
    bar = tqdm(total=len(runs), initial=len(runs) - len(todo), desc="experiments", unit="run",
               disable=not progress)
    for index, _, seconds in in_parallel(drive, calls, workers):
        timings[f"run_{todo[index].name}_s"] = seconds
        write_json(out / "timings.json", timings)
        bar.update(1)
    bar.close()
    results = evaluate(out, runs, models_dir, study)
    results["timings_s"] = timings
    write_json(out / "results.json", results)
    write_report(out, results)
    return results


