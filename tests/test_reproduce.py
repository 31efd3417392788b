"""ebnn-drake reproduce end to end on a tiny study (real collect, train, drives, report), its
resume, the Table I arithmetic, and shipping the learners it trained."""

import json

import pytest

from ebnn_drake.cli import main
from ebnn_drake.config import Config, TrackConfig
from ebnn_drake.learning.checkpoint import load_checkpoint, load_policy
from ebnn_drake.reproduce import reproduce
from ebnn_drake.study import StudyConfig, planned_runs, usage_drops, usage_table
from ebnn_drake.weights import ship

SMALL = Config(track=TrackConfig(6.0, 5.0, 3.0))


def tiny_study(**overrides):
    return StudyConfig(profile="tiny", collect_laps=2, recovery_std=0.1,
                       epochs={"gps": 1, "left": 1, "right": 1}, laps=1, corrupted_trials=1,
                       ensemble_trials=1, **overrides)


@pytest.fixture(scope="module")
def study_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("study")
    reproduce(out, tiny_study(), SMALL, progress=False)
    return out


def test_study_writes_every_stage_and_the_report(study_dir):
    assert (study_dir / "data" / "manifest.json").exists()
    for learner in ("gps", "left", "right"):
        assert (study_dir / "models" / learner / "metrics.json").exists()
    names = [r.name for r in planned_runs(tiny_study())]
    assert len(names) == 3 + 3 + 2 + 1
    for name in names:
        assert json.loads((study_dir / "runs" / name / "summary.json").read_text())
    results = json.loads((study_dir / "results.json").read_text())
    assert set(results["experiments"]) == {"1", "2", "3", "4"}
    assert all(isinstance(e["pass"], bool) for e in results["experiments"].values())
    report = (study_dir / "report.md").read_text()
    for heading in ("Experiment 1", "Experiment 2", "Experiment 3", "Experiment 4", "Table I"):
        assert heading in report
    assert (study_dir / "usage.png").stat().st_size > 0
    assert (study_dir / "runs" / "ensemble_paper_0" / "replay.html").stat().st_size > 0


def test_rerun_resumes_without_driving_again(study_dir):
    summary = study_dir / "runs" / "alone_clean_gps" / "summary.json"
    before = summary.stat().st_mtime_ns
    checkpoint = study_dir / "models" / "left" / "checkpoint.pt"
    checkpoint_before = checkpoint.stat().st_mtime_ns
    reproduce(study_dir, tiny_study(), SMALL, progress=False)
    assert summary.stat().st_mtime_ns == before
    assert checkpoint.stat().st_mtime_ns == checkpoint_before
    # A run without its summary (interrupted) is driven again.
    summary.unlink()
    reproduce(study_dir, tiny_study(), SMALL, progress=False)
    assert summary.exists()


def test_ship_keeps_weights_and_provenance_only(study_dir, tmp_path):
    ship(study_dir, tmp_path)
    state = load_checkpoint(tmp_path / "gps" / "checkpoint.pt")
    assert "optimizer" not in state and state["epoch"] == 1
    load_policy(tmp_path / "left" / "checkpoint.pt")
    provenance = json.loads((tmp_path / "provenance.json").read_text())
    assert len(provenance["dataset_manifest_sha256"]) == 64
    assert provenance["learners"]["gps"]["seed"] == 0
    assert "ebnn-drake reproduce" in provenance["command"]
    assert "Table I" in (tmp_path / "study_report.md").read_text()


def block(faulted, ticks, gps, left, right):
    return {"faulted": faulted, "ticks": ticks,
            "usage": {"gps": gps, "left": left, "right": right, "fail_safe": 0.0}}


def test_usage_table_weights_blocks_by_ticks_and_checks_the_drops():
    trial = {"usage": {"blocks": [block([], 100, 80.0, 10.0, 10.0),
                                  block(["gps"], 50, 10.0, 50.0, 40.0),
                                  block([], 300, 60.0, 20.0, 20.0),
                                  block(["left", "right"], 50, 90.0, 6.0, 4.0)]}}
    table = usage_table([trial])
    assert table["clean"]["gps"] == pytest.approx(65.0)  # (80 * 100 + 60 * 300) / 400
    assert table["GPS noise"] == {"gps": 10.0, "left": 50.0, "right": 40.0, "fail_safe": 0.0}
    assert usage_drops(table) == {"gps in GPS noise": True, "left in both cameras": True,
                                  "right in both cameras": True}
    table["both cameras"]["right"] = 30.0
    assert not usage_drops(table)["right in both cameras"]


def test_bad_study_yaml_is_exit_2(tmp_path, capsys):
    bad = tmp_path / "study.yaml"
    bad.write_text("laps: 3\nno_such_key: 1\n")
    assert main(["reproduce", "--study", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert "no_such_key" in capsys.readouterr().err


def test_unknown_selector_in_the_study_is_exit_2(tmp_path, capsys):
    study = tmp_path / "study.yaml"
    study.write_text("selector: fastest\n")
    assert main(["reproduce", "--study", str(study), "--models", str(tmp_path),
                 "--out", str(tmp_path / "o")]) == 2
    assert "fastest" in capsys.readouterr().err
