"""The shipped cpu-profile learner sets (each set's provenance.json names its command).

Each learner's ``<learner>/checkpoint.pt`` holds the weights only (no optimizer state) and its
``metrics.json`` the training metrics; ``provenance.json`` names the command, the seeds and the
SHA-256 of the dataset manifest they were trained on."""

from pathlib import Path

from ebnn_drake.config import LEARNERS, ConfigError

WEIGHTS_DIR = Path(__file__).parent / "cpu"  # Where `reproduce` ships (python -m ...weights).
# The set every command drives with unless told otherwise (docs/results/many_ovals).
DEFAULT_SET = "cpu_ovals"


def shipped_models(name=DEFAULT_SET):
    """The directory of a shipped learner set (the layout ``ebnn-drake train`` writes):
    ``cpu_ovals`` (the default: training seed 0 on 100 drawn ovals, one per episode, its GPS
    net reading the oval; the many_ovals campaign), ``cpu_ovals_s1``, ``cpu_ovals_s2`` (seeds
    1 and 2); ``cpu``, ``cpu_s1``, ``cpu_s2`` (seeds 0-2 on the study's standing-start data on
    the default oval, what ``reproduce`` trains: the default before, and what most reports in
    docs/results ran on); ``cpu_expert100`` (the seed-0 set before those, on 20 five-lap
    episodes)."""
    directory = WEIGHTS_DIR.parent / name
    missing = [n for n in LEARNERS if not (directory / n / "checkpoint.pt").exists()]
    if missing:
        shipped = sorted(p.parent.name for p in WEIGHTS_DIR.parent.glob("*/provenance.json"))
        raise ConfigError(f"shipped weights {name!r} missing for {missing} under {directory} "
                          f"(shipped: {shipped}); reinstall the package, or run `ebnn-drake "
                          "reproduce` and pass --models to `ebnn-drake drive`")
    return directory


SHIPPED = "shipped"  # ``shipped``: the default set; ``shipped/NAME``: another shipped set.


def models_directory(models=None):
    """A learners directory from what a user passes: None or ``shipped`` (the default
    shipped set), ``shipped/NAME`` (another shipped set, e.g. shipped/cpu) or a path."""
    models = SHIPPED if models is None else str(models)
    if models == SHIPPED or models.startswith(f"{SHIPPED}/"):
        return shipped_models(models.partition("/")[2] or DEFAULT_SET)
    return Path(models).resolve()


def ship(study_dir, dest=WEIGHTS_DIR):
    """Copies the learners of an ``ebnn-drake reproduce --out STUDY_DIR`` into ``dest``: the
    weights without optimizer state, the metrics, and provenance.json (the study's settings,
    training seeds and the SHA-256 of its dataset manifest). ``python -m ebnn_drake.weights
    STUDY_DIR`` runs it. The study's report.md and results.json are copied beside them."""
    import json
    import shutil

    from ebnn_drake.files import write_json

    study_dir, dest = Path(study_dir), Path(dest)
    results = json.loads((study_dir / "results.json").read_text())
    provenance = {
        "command": f"ebnn-drake reproduce --profile {results['study']['profile']} "
                   f"--out {study_dir}",
        "study": results["study"], "learners": _copy_learners(study_dir / "models", dest),
        **_dataset_provenance(study_dir / "data"),
        "experiments_pass": {k: v["pass"] for k, v in results["experiments"].items()}}
    write_json(dest / "provenance.json", provenance)
    # The study's numbers travel with the weights (its figures stay in STUDY_DIR).
    shutil.copy(study_dir / "results.json", dest / "study_results.json")
    shutil.copy(study_dir / "report.md", dest / "study_report.md")
    return dest


def ship_campaign_set(campaign_dir, set_name, dest, spec=None):
    """Copies one learner set trained by ``ebnn-drake campaign [--spec SPEC] --out
    CAMPAIGN_DIR`` into ``dest`` (weights only, metrics, provenance.json naming the campaign,
    its spec entry and the dataset manifest's SHA-256); ``spec``: the spec as given to the
    command (default: the spec's name, for a shipped spec)."""
    import json

    from ebnn_drake.files import write_json

    campaign_dir, dest = Path(campaign_dir), Path(dest)
    planned = json.loads((campaign_dir / "campaign.json").read_text())["spec"]
    entry = next(e for e in planned["learner_sets"]
                 if any(set_name == f"{e['name']}_s{seed}" for seed in e["seeds"]))
    provenance = {
        "command": f"ebnn-drake campaign --spec {spec or planned['name']} --out {campaign_dir}",
        "learner_set": set_name, "spec_entry": entry,
        "learners": _copy_learners(campaign_dir / "models" / set_name, dest),
        **_dataset_provenance(Path(entry["dataset"]["path"]))}
    write_json(dest / "provenance.json", provenance)
    return dest


def _copy_learners(models_dir, dest):
    """Weights-only copies of ``models_dir/<learner>`` (checkpoint, metrics, and the fail-safe
    calibration and feature density where it has them) in ``dest``; returns {learner: epochs,
    seed, train_config}."""
    import shutil

    from ebnn_drake.learning.calibration import CALIBRATION
    from ebnn_drake.learning.checkpoint import (
        check_sensor,
        load_checkpoint,
        model_from_checkpoint,
        save_checkpoint,
    )
    from ebnn_drake.learning.density import DENSITY

    learners = {}
    for learner in LEARNERS:
        source = Path(models_dir) / learner
        state = load_checkpoint(source / "checkpoint.pt")
        check_sensor(state, learner, source / "checkpoint.pt")
        (dest / learner).mkdir(parents=True, exist_ok=True)
        save_checkpoint(dest / learner / "checkpoint.pt", model_from_checkpoint(state),
                        state["spec"], learner, epoch=state["epoch"],
                        train_config=state["train_config"])
        shutil.copy(source / "metrics.json", dest / learner / "metrics.json")
        for name in (CALIBRATION, DENSITY):  # For the fail-safe and the density gate.
            if (source / name).exists():
                shutil.copy(source / name, dest / learner / name)
        learners[learner] = {"epochs": state["epoch"], "seed": state["train_config"]["seed"],
                             "train_config": state["train_config"]}
    return learners


def _dataset_provenance(dataset_dir):
    import hashlib
    import json

    manifest = Path(dataset_dir) / "manifest.json"
    return {"dataset_manifest_sha256": hashlib.sha256(manifest.read_bytes()).hexdigest(),
            "dataset_frames": sum(s["frames"] for s in json.loads(manifest.read_text())["shards"])}
