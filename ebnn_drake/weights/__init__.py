"""The shipped cpu-profile learners, produced by ``ebnn-drake reproduce`` (see provenance.json).

Each learner's ``<learner>/checkpoint.pt`` holds the weights only (no optimizer state) and its
``metrics.json`` the training metrics; ``provenance.json`` names the command, the seeds and the
SHA-256 of the dataset manifest they were trained on."""

from pathlib import Path

from ebnn_drake.config import LEARNERS, ConfigError

WEIGHTS_DIR = Path(__file__).parent / "cpu"


def shipped_models():
    """The directory of the shipped learners (the layout ``ebnn-drake train`` writes)."""
    missing = [n for n in LEARNERS if not (WEIGHTS_DIR / n / "checkpoint.pt").exists()]
    if missing:
        raise ConfigError(f"shipped weights missing for {missing} under {WEIGHTS_DIR}; "
                          "reinstall the package, or run `ebnn-drake reproduce` and pass "
                          "--models to `ebnn-drake drive`")
    return WEIGHTS_DIR


def ship(study_dir, dest=WEIGHTS_DIR):
    """Copies the learners of an ``ebnn-drake reproduce --out STUDY_DIR`` into ``dest``: the
    weights without optimizer state, the metrics, and provenance.json (the study's settings,
    training seeds and the SHA-256 of its dataset manifest). ``python -m ebnn_drake.weights
    STUDY_DIR`` runs it. The study's report.md and results.json are copied beside them."""
    import hashlib
    import json
    import shutil

    from ebnn_drake.files import write_json
    from ebnn_drake.learning.checkpoint import (
        check_sensor,
        load_checkpoint,
        model_from_checkpoint,
        save_checkpoint,
    )

    study_dir, dest = Path(study_dir), Path(dest)
    results = json.loads((study_dir / "results.json").read_text())
    manifest = study_dir / "data" / "manifest.json"
    learners = {}
    for learner in LEARNERS:
        source = study_dir / "models" / learner
        state = load_checkpoint(source / "checkpoint.pt")
        check_sensor(state, learner, source / "checkpoint.pt")
        (dest / learner).mkdir(parents=True, exist_ok=True)
        save_checkpoint(dest / learner / "checkpoint.pt", model_from_checkpoint(state),
                        state["spec"], learner, epoch=state["epoch"],
                        train_config=state["train_config"])
        shutil.copy(source / "metrics.json", dest / learner / "metrics.json")
        learners[learner] = {"epochs": state["epoch"], "seed": state["train_config"]["seed"],
                             "train_config": state["train_config"]}
    provenance = {
        "command": f"ebnn-drake reproduce --profile {results['study']['profile']} "
                   f"--out {study_dir}",
        "study": results["study"], "learners": learners,
        "dataset_manifest_sha256": hashlib.sha256(manifest.read_bytes()).hexdigest(),
        "dataset_frames": sum(s["frames"] for s in json.loads(manifest.read_text())["shards"]),
        "experiments_pass": {k: v["pass"] for k, v in results["experiments"].items()}}
    write_json(dest / "provenance.json", provenance)
    # The study's numbers travel with the weights (its figures stay in STUDY_DIR).
    shutil.copy(study_dir / "results.json", dest / "study_results.json")
    shutil.copy(study_dir / "report.md", dest / "study_report.md")
    return dest
