"""Campaigns: grids of trainings and drives, each a Ray task, resumable, with metrics and CIs.

``ebnn-drake campaign --spec FILE.yaml --out DIR`` loads a :class:`CampaignSpec`, plans every
task, checks the whole plan (a bad spec is a ConfigError before any task starts), runs what is
not done yet on Ray, and writes ``campaign.json`` and ``campaign.md`` (campaign_report.py).

Tasks, each writing into its own place (the first two resume inside a task, too):

- ``collect``: expert demonstrations into a dataset directory, if it is not complete;
- ``train``: one learner of one learner set into ``DIR/models/<set>/<learner>`` (done when its
  ``metrics.json`` has the configured epochs; an interrupted one resumes after its last epoch);
- ``drive``: one drive into ``DIR/drives/<grid>/<set>/<run>`` (done when its ``result.json``,
  written last and atomically, exists).

A task that raises, or whose worker dies, gets an ``error.json`` beside its results; the others
go on, the report lists it, and a rerun tries it again. Tasks write their results into ``DIR``
themselves: on a multi-node cluster ``DIR`` must be on a file system that every node mounts
(as Ray's own docs assume for shared outputs).
"""

import dataclasses
import json
import math
import os
import signal
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

from pydrake.common.yaml import yaml_load_typed

from ebnn_drake.config import LEARNERS, YAML_ERRORS, Config, ConfigError
from ebnn_drake.faults import ScenarioError, load_scenario
from ebnn_drake.files import read_json, write_json
from ebnn_drake.learning.models import PROFILES
from ebnn_drake.learning.train import LEARNER_DEFAULTS, TrainConfig
from ebnn_drake.study import StudyConfig
from ebnn_drake.systems.min_variance_selector import SelectorConfig
from ebnn_drake.weights import models_directory

SPECS_DIR = Path(__file__).parent / "campaigns"
CONTROLLERS = (*LEARNERS, "ensemble")

# Every TrainConfig field a learner set may override; None keeps the learner's default
# (train.LEARNER_DEFAULTS, then TrainConfig's).
TrainOverrides = dataclasses.make_dataclass(
    "TrainOverrides",
    [(f.name, f.type | None, None) for f in dataclasses.fields(TrainConfig)
     if f.name not in ("learner", "profile", "seed")])


_RECIPE = StudyConfig()  # A dataset's defaults are what `ebnn-drake reproduce` collects.


@dataclass
class DatasetSpec:
    """Expert demonstrations (ebnn-drake collect), collected by the campaign into ``path``
    (relative to the working directory) unless they are there already; by default the
    study's recipe (study.StudyConfig)."""

    path: str = "runs/datasets/expert100_launches"
    laps: int = _RECIPE.collect_laps
    laps_per_shard: int = _RECIPE.laps_per_shard
    recovery_std: float = _RECIPE.recovery_std
    random_start: bool = _RECIPE.random_start
    # Standing starts off the line: lateral (m) and heading (rad) bounds (collect.collect).
    start_offset: list[float] = field(default_factory=lambda: list(_RECIPE.start_offset))
    # Each episode on its own oval, drawn within [straight min, max, radius min, max, width
    # min, max] metres (collect.episode_start); empty: the config's oval.
    random_track: list[float] = field(default_factory=lambda: list(_RECIPE.random_track))
    config: Config = field(default_factory=Config)  # The world the expert drives in.


@dataclass
class LearnerSet:
    """One set of the three learners: an existing models directory (``models``; ``shipped``
    is the package's, ``shipped/cpu_s1`` another shipped set), or trained by the campaign, one set per training seed (named
    ``<name>_s<seed>``). With both, the learners in ``learners`` are trained and the others
    come from ``models`` (e.g. a GPS-only variant beside the shipped cameras)."""

    name: str = ""
    # Sets of one group are pooled in the report as training seeds of one condition (e.g. the
    # shipped learners beside two more seeds trained here); default: the set's own name.
    group: str = ""
    models: str = ""
    seeds: list[int] = field(default_factory=list)
    learners: list[str] = field(default_factory=lambda: list(LEARNERS))
    dataset: DatasetSpec = field(default_factory=DatasetSpec)
    profile: str = "cpu"
    train: TrainOverrides = field(default_factory=TrainOverrides)


@dataclass
class DriveGrid:
    """Every combination of learner set x controller x scenario x selector x drive seed.

    ``scenarios`` are built-in names or YAML files; ``{controller}`` in one is replaced by the
    controller's name (``{controller}_after_4``: each learner alone on its own fault). A drive
    seed s runs with ``config.seed + s``. ``laps`` 0 drives the scenario's laps."""

    name: str = ""
    learner_sets: list[str] = field(default_factory=list)  # Set or group names; empty: all.
    controllers: list[str] = field(default_factory=lambda: ["ensemble"])
    scenarios: list[str] = field(default_factory=lambda: ["paper"])
    selectors: list[SelectorConfig] = field(default_factory=lambda: [SelectorConfig()])
    seeds: list[int] = field(default_factory=list)
    laps: int = 0
    config: Config = field(default_factory=Config)
    # Write replay.html for the first seed of each condition in its first learner set.
    replay: bool = True
    # The ensemble the grid measures, for issue #9's survival criteria: they are checked over
    # the grids of each variant apart ("": the spec's own; an ablation names its own).
    variant: str = ""


@dataclass
class CampaignSpec:
    name: str = "campaign"
    learner_sets: list[LearnerSet] = field(default_factory=list)
    drives: list[DriveGrid] = field(default_factory=list)
    bootstrap_resamples: int = 1000
    confidence: float = 0.95


def load_spec(name_or_path):
    """A shipped spec by name (ebnn_drake/campaigns/NAME.yaml) or a spec YAML file."""
    path = SPECS_DIR / f"{name_or_path}.yaml"
    if not path.is_file():
        path = Path(name_or_path)
    if not path.is_file():
        shipped = sorted(p.stem for p in SPECS_DIR.glob("*.yaml"))
        raise ConfigError(f"no campaign spec {name_or_path!r}: give a YAML file or one of "
                          f"{shipped}")
    try:
        return yaml_load_typed(schema=CampaignSpec, filename=str(path))
    except YAML_ERRORS as e:
        raise ConfigError(f"invalid campaign spec {path}: {' '.join(str(e).split())}") from None


@dataclass
class Task:
    key: str          # Unique; for train and drive tasks also the directory under the out dir.
    kind: str         # collect | train | drive
    args: dict
    deps: list = field(default_factory=list)  # Keys of the tasks this one needs first.
    set: str = ""     # The learner set it trains or drives.


@dataclass
class Plan:
    tasks: dict = field(default_factory=dict)    # key -> Task
    sets: dict = field(default_factory=dict)     # set name -> {learner: directory}
    group_of: dict = field(default_factory=dict)  # set name -> group
    members: dict = field(default_factory=dict)  # entry or group name -> [set names]
    conditions: list = field(default_factory=list)

    def add_set(self, entry, name, learners):
        if name in self.sets:
            raise ConfigError(f"campaign spec: two learner sets are named {name!r}")
        self.sets[name] = learners
        group = entry.group or entry.name
        self.group_of[name] = group
        for label in dict.fromkeys((entry.name, group)):
            self.members.setdefault(label, []).append(name)

    def submission_order(self, tasks):
        """Collections first, then set after set: a set's trainings, then its drives grid
        after grid. Tasks are handed to Ray in this order as CPUs free up, so the results of
        one learner set (an ablation's variant, say) are complete before the next set starts."""
        sets, grids = list(self.sets), list(dict.fromkeys(c["grid"] for c in self.conditions))
        kinds = ("collect", "train", "drive")
        return sorted(tasks, key=lambda t: (
            t.kind != "collect", sets.index(t.set) if t.set else -1, kinds.index(t.kind),
            grids.index(t.args["grid"]) if t.kind == "drive" else -1))


def plan(spec, out):
    """Every task of ``spec`` (Plan); raises ConfigError on a bad spec. Paths in the tasks are
    absolute: a worker on another node may start in another working directory."""
    out = Path(out).resolve()
    the_plan = Plan()
    if not spec.learner_sets:
        raise ConfigError("campaign spec: learner_sets is empty")
    if not spec.drives:
        raise ConfigError("campaign spec: drives is empty")
    if spec.bootstrap_resamples < 100 or not 0 < spec.confidence < 1:
        raise ConfigError("campaign spec: need bootstrap_resamples >= 100 and 0 < confidence < 1")
    for entry in spec.learner_sets:
        _add_learner_set(entry, out, the_plan)
    for grid in spec.drives:
        _add_grid(grid, out, the_plan)
    return the_plan


def _add_learner_set(entry, out, the_plan):
    where = f"learner set {entry.name!r}"
    if not entry.name or "/" in entry.name:
        raise ConfigError(f"campaign spec: every learner set needs a name without '/', got "
                          f"{entry.name!r}")
    unknown = set(entry.learners) - set(LEARNERS)
    if unknown:
        raise ConfigError(f"{where}: unknown learners {sorted(unknown)}; choose from {LEARNERS}")
    base = models_directory(entry.models) if entry.models else None
    if not entry.seeds:
        if base is None:
            raise ConfigError(f"{where}: give models (a directory) or training seeds")
        missing = [n for n in LEARNERS if not (base / n / "checkpoint.pt").is_file()]
        if missing:
            raise ConfigError(f"{where}: models directory {base} has no checkpoint for "
                              f"{missing} (expected {base}/<learner>/checkpoint.pt)")
        the_plan.add_set(entry, entry.name, {n: base / n for n in LEARNERS})
        return
    if entry.profile not in PROFILES:
        raise ConfigError(f"{where}: unknown profile {entry.profile!r}; choose from "
                          f"{sorted(PROFILES)}")
    kept = [n for n in LEARNERS if n not in entry.learners]
    if kept and (base is None or any(not (base / n / "checkpoint.pt").is_file() for n in kept)):
        raise ConfigError(f"{where}: trains only {entry.learners}; the others ({kept}) need "
                          "a models directory with their checkpoints")
    overrides = {k: v for k, v in dataclasses.asdict(entry.train).items() if v is not None}
    dataset = dataclasses.replace(entry.dataset, path=str(Path(entry.dataset.path).resolve()))
    tasks = the_plan.tasks
    data_key = f"collect {dataset.path}"
    if data_key not in tasks:
        tasks[data_key] = Task(data_key, "collect", dataclasses.asdict(dataset))
    for seed in entry.seeds:
        name = f"{entry.name}_s{seed}"
        learners = {n: base / n for n in kept}
        for learner in entry.learners:
            key = f"models/{name}/{learner}"
            options = LEARNER_DEFAULTS[learner] | overrides
            try:
                TrainConfig(learner, entry.profile, seed=seed, **options)
            except (TypeError, ValueError) as e:
                raise ConfigError(f"{where}: {e}") from None
            tasks[key] = Task(key, "train", {
                "dataset": dataset.path, "learner": learner, "profile": entry.profile,
                "seed": seed, "options": options, "out": str(out / key)},
                deps=[data_key], set=name)
            learners[learner] = out / key
        the_plan.add_set(entry, name, learners)


def _add_grid(grid, out, the_plan):
    """Adds a grid's drive tasks and its conditions (one per group x controller x scenario x
    selector: the drives over the group's learner sets and the seeds, pooled in the report)."""
    where = f"drive grid {grid.name!r}"
    if not grid.name or "/" in grid.name:
        raise ConfigError(f"campaign spec: every drive grid needs a name without '/', got "
                          f"{grid.name!r}")
    if not grid.seeds:
        raise ConfigError(f"{where}: no drive seeds")
    tasks, sets = the_plan.tasks, the_plan.sets
    unknown = [n for n in grid.learner_sets if n not in the_plan.members]
    if unknown:
        raise ConfigError(f"{where}: unknown learner sets {unknown}; the spec has "
                          f"{list(the_plan.members)}")
    chosen = [s for n in grid.learner_sets for s in the_plan.members[n]] or list(sets)
    groups = {}
    for name in dict.fromkeys(chosen):
        groups.setdefault(the_plan.group_of[name], []).append(name)
    bad = [c for c in grid.controllers if c not in CONTROLLERS]
    if bad:
        raise ConfigError(f"{where}: unknown controllers {bad}; choose from {CONTROLLERS}")
    try:
        config = grid.config.validate()
        for selector in grid.selectors:
            selector.validate()
    except ValueError as e:
        raise ConfigError(f"{where}: {e}") from None
    for run in _runs(grid, where):
        for group, members in groups.items():
            condition = {"grid": grid.name, "variant": grid.variant, "group": group,
                         **{k: run[k] for k in ("controller", "scenario", "selector")},
                         "drives": []}
            for set_index, set_name in enumerate(members):
                for seed_index, seed in enumerate(grid.seeds):
                    key = f"drives/{grid.name}/{set_name}/{run['name']}_s{seed}"
                    if key in tasks:
                        raise ConfigError(f"{where}: drive {key} is planned twice")
                    selector = run["selector_config"]
                    tasks[key] = Task(key, "drive", {
                        "config": dataclasses.asdict(
                            dataclasses.replace(config, seed=config.seed + seed)),
                        "controller": run["controller"], "scenario": run["source"],
                        "laps": run["laps"],
                        "selector": dataclasses.asdict(selector) if selector else None,
                        "models": {n: str(p) for n, p in sets[set_name].items()},
                        "replay": grid.replay and set_index == 0 and seed_index == 0,
                        "out": str(out / key), "set": set_name, "seed": seed,
                        "grid": grid.name, "selector_label": run["selector"]},
                        deps=[k for k, t in tasks.items() if t.kind == "train"
                              and t.set == set_name], set=set_name)
                    condition["drives"].append(key)
            the_plan.conditions.append(condition)


def _runs(grid, where):
    """The grid's controller x scenario x selector combinations (a selector only for the
    ensemble), each {name, controller, source, scenario, laps, selector, selector_config}."""
    strategies = [s.strategy for s in grid.selectors]
    for controller in grid.controllers:
        selectors = list(enumerate(grid.selectors)) if controller == "ensemble" else [(0, None)]
        for pattern in grid.scenarios:
            source = pattern.replace("{controller}", controller)
            try:
                scenario = load_scenario(source)
            except ScenarioError as e:
                raise ConfigError(f"{where}: {e}") from None
            for index, selector in selectors:
                label = "alone" if selector is None else (
                    selector.strategy if strategies.count(selector.strategy) == 1
                    else f"{selector.strategy}{index}")
                yield {"name": f"{controller}_{scenario.name}_{label}", "controller": controller,
                       "source": source, "scenario": scenario.name,
                       "laps": grid.laps or scenario.laps, "selector": label,
                       "selector_config": selector}


# --- Doing the tasks -----------------------------------------------------------------------

def is_done(task, out):
    """Whether ``task``'s results are complete (an unreadable record is not: the task runs
    and says what is wrong with it)."""
    if task.kind == "drive":
        return (Path(out) / task.key / "result.json").exists()
    args = task.args
    try:
        if task.kind == "collect":  # args: a DatasetSpec as a dict.
            manifest = read_json(Path(args["path"]) / "manifest.json")
            return manifest is not None and len(manifest.get("shards", [])) >= math.ceil(
                args["laps"] / args["laps_per_shard"])
        metrics = read_json(Path(args["out"]) / "metrics.json")
        return metrics is not None and metrics.get("epochs") == args["options"].get("epochs")
    except (ValueError, AttributeError, TypeError):
        return False


def execute(kind, args):
    """Runs one task in this process (a Ray worker)."""
    if kind == "collect":
        from ebnn_drake.collect import collect
        collect(_from_dict(Config, args["config"]), args["laps"], args["path"],
                args["laps_per_shard"],
                recovery_std=args["recovery_std"], random_start=args["random_start"],
                start_offset=tuple(args["start_offset"]),
                random_track=args.get("random_track", []), progress=False)
    elif kind == "train":
        from ebnn_drake.learning.train import train
        train(args["dataset"], args["learner"], args["profile"], args["out"],
              seed=args["seed"], progress=False, **args["options"])
    else:
        _drive(args)
    return kind


def _drive(args):
    import numpy as np

    from ebnn_drake.campaign_metrics import drive_metrics
    from ebnn_drake.run import drive

    out = Path(args["out"])
    config = _from_dict(Config, args["config"])
    selector = _from_dict(SelectorConfig, args["selector"]) if args["selector"] else None
    summary = read_json(out / "summary.json")
    if summary is None:
        summary = drive(config, args["controller"], args["laps"], args["scenario"], out,
                        models_dir=args["models"], selector_config=selector,
                        progress=False, replay=args["replay"])
    arrays = dict(np.load(out / "log.npz"))
    result = {k: args[k] for k in ("grid", "set", "seed", "controller", "scenario")}
    result["selector"] = args["selector_label"]
    # What it ran with: a report regenerated after a default changed can tell these apart.
    result["ran_with"] = ran_with(args)
    result.update(drive_metrics(arrays, summary, selector or SelectorConfig()))
    write_json(out / "result.json", result)


def ran_with(args):
    """A drive task's selector and config, as its result.json records them (JSON types)."""
    return json.loads(json.dumps({"selector": args["selector"], "config": args["config"]}))


def _from_dict(schema, data):
    """A dataclass (nested) from its asdict() form; a field missing there keeps its default."""
    kwargs = {}
    for f in dataclasses.fields(schema):
        if f.name in data:
            value = data[f.name]
            kwargs[f.name] = (_from_dict(f.type, value) if dataclasses.is_dataclass(f.type)
                              else value)
    return schema(**kwargs)


def run_campaign(spec, out, address=None, workers=None, progress=True, run=True):
    """Plans ``spec``, runs the tasks not done yet on Ray (unless ``run`` is False: the report
    of what is done so far) and writes the report; returns the campaign dict (also in
    ``out/campaign.json``). Without ``address`` a local Ray with ``workers`` CPUs (default:
    all) is started and shut down at the end."""
    import ray

    from ebnn_drake.campaign_report import write_campaign

    out = Path(out)
    the_plan = plan(spec, out)  # Raises before anything starts.
    out.mkdir(parents=True, exist_ok=True)
    pending = the_plan.submission_order(
        [t for t in the_plan.tasks.values() if run and not is_done(t, out)])
    started = time.perf_counter()
    errors = {}
    if pending:
        try:
            errors = _run_pending(ray, spec, the_plan, pending, out, address, workers, progress)
        except BaseException:  # Interrupted: its time still counts in the campaign's wall time.
            _record_invocation(out, time.perf_counter() - started, interrupted=True)
            raise
    wall_s = _record_invocation(out, time.perf_counter() - started)
    for task in the_plan.tasks.values():
        if task.key not in errors:
            errors.update(_read_error(task, out))
    return write_campaign(out, spec, the_plan, errors, wall_s)


def _record_invocation(out, wall_s, interrupted=False):
    """Appends this invocation to ``out/invocations.json`` (the report sums them); returns
    ``wall_s``."""
    entry = {"finished": time.strftime("%Y-%m-%d %H:%M:%S"), "wall_time_s": round(wall_s, 1)}
    if interrupted:
        entry["interrupted"] = True
    write_json(out / "invocations.json", (read_json(out / "invocations.json") or []) + [entry])
    return wall_s


def _run_pending(ray, spec, the_plan, pending, out, address, workers, progress):
    """Runs ``pending`` on a Ray started (or joined, with ``--address``) for this call."""
    from tqdm import tqdm

    # "local": a new Ray of our own, even where `ray start` left one running here.
    ray.init(address=address or "local",
             num_cpus=None if address else (workers or os.cpu_count()),
             include_dashboard=False, log_to_driver=False, configure_logging=False,
             runtime_env={"env_vars": {"EBNN_DRAKE_THREADS": "1"}})
    # Ctrl-C and SIGTERM (a scheduler, `kill`; a background job ignores Ctrl-C) only ask
    # to stop: the loop raises KeyboardInterrupt at its next turn (within a second), so a
    # signal that lands inside a Ray call is not lost. Ray is shut down, nothing is left.
    _STOP.clear()
    previous = {s: signal.signal(s, _request_stop) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        return _run_on_ray(ray, pending, out, tqdm(total=len(the_plan.tasks),
                           initial=len(the_plan.tasks) - len(pending), unit="task",
                           desc=f"campaign {spec.name}", disable=not progress))
    finally:
        ray.shutdown()
        for s, handler in previous.items():
            signal.signal(s, handler)


_STOP = []  # The signals received while a campaign runs.


def _request_stop(signum, frame):
    _STOP.append(signum)


def _run_on_ray(ray, pending, out, bar):
    """Runs ``pending`` (in submission order) with at most one task per CPU in flight; a task
    starts once its dependencies have finished, and one whose dependency failed is recorded as
    failed without running."""
    remote = ray.remote(num_cpus=1, max_retries=0)(execute)
    capacity = max(1, int(ray.cluster_resources().get("CPU", 1)))
    waiting, running, errors = list(pending), {}, {}
    unfinished = {t.key for t in pending}
    while waiting or running:
        if _STOP:
            raise KeyboardInterrupt
        for task in list(waiting):
            if len(running) >= capacity:
                break
            failed = [k for k in task.deps if k in errors]
            if failed:
                waiting.remove(task)
                unfinished.discard(task.key)
                errors[task.key] = _record_error(
                    task, out, RuntimeError(f"not run: its dependency {failed[0]} failed"))
                bar.update(1)
            elif not unfinished.intersection(task.deps):
                waiting.remove(task)
                _clear_error(task, out)
                running[remote.remote(task.kind, task.args)] = task
        if not running:
            continue
        # A timeout, so that Ctrl-C (KeyboardInterrupt) stops the campaign within a second.
        ready, _ = ray.wait(list(running), num_returns=1, timeout=1.0)
        if not ready:
            continue
        task = running.pop(ready[0])
        unfinished.discard(task.key)
        try:
            ray.get(ready[0])
        except ray.exceptions.RayError as e:  # The task raised or its worker died.
            errors[task.key] = _record_error(task, out, e)
        bar.update(1)
        bar.set_postfix(failed=len(errors))
    bar.close()
    return errors


def _error_path(task, out):
    base = Path(task.args["path"]) if task.kind == "collect" else Path(out) / task.key
    return base / "error.json"


def _record_error(task, out, error):
    cause = getattr(error, "cause", None) or error
    message = f"{type(cause).__name__}: {cause}".strip().splitlines()
    record = {"task": task.key, "error": message[0] if message else repr(error),
              "detail": "".join(traceback.format_exception(error))[-4000:]}
    path = _error_path(task, out)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_json(path, record)
    return record


def _read_error(task, out):
    record = read_json(_error_path(task, out))
    return {task.key: record} if record and not is_done(task, out) else {}


def _clear_error(task, out):
    _error_path(task, out).unlink(missing_ok=True)

