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
from ebnn_drake.run import drive
from ebnn_drake.study import StudyConfig, evaluate, planned_runs
from ebnn_drake.study_report import write_report
from ebnn_drake.systems.min_variance_selector import SelectorConfig


def reproduce(out_dir, study=None, config=None, models_dir=None, progress=True):
    """Runs (or resumes) the study into ``out_dir``; returns the results dict also written to
    ``results.json`` beside ``report.md``. With ``models_dir`` the collect and train stages are
    skipped and those learners drive."""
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
        collect(config, study.collect_laps, out / "data", recovery_std=study.recovery_std,
                progress=progress, random_start=study.random_start)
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
    for run in tqdm(runs, desc="experiments", unit="run", disable=not progress):
        run_dir = out / "runs" / run.name
        if (run_dir / "summary.json").exists():
            continue
        started = time.perf_counter()
        drive(dataclasses.replace(config, seed=config.seed + run.seed), run.controller,
              run.laps, run.scenario, run_dir, models_dir=models_dir, selector_config=selector,
              progress=progress, replay=run.replay)
        timings[f"run_{run.name}_s"] = time.perf_counter() - started
        write_json(out / "timings.json", timings)
    results = evaluate(out, runs, models_dir, study)
    results["timings_s"] = timings
    write_json(out / "results.json", results)
    write_report(out, results)
    return results


