"""ebnn-drake reproduce end to end on a tiny study (real collect, train, drives, report), its
resume, the pass rules and the Table I arithmetic, and shipping the learners it trained."""

import json
import re
from pathlib import Path

import pytest

from ebnn_drake.cli import main
from ebnn_drake.files import write_json
from ebnn_drake.learning.checkpoint import load_checkpoint, load_policy
from ebnn_drake.reproduce import reproduce
from ebnn_drake.study import StudyConfig, evaluate, planned_runs, usage_drops, usage_table
from ebnn_drake.weights import ship

# Each episode on its own oval near the small one, as the default learners were trained.
TINY_OVALS = [5.0, 7.0, 4.5, 5.5, 2.8, 3.2]
PAPER_SHORT = str(Path(__file__).parent / "data" / "paper_short.yaml")


def tiny_study(**overrides):
    return StudyConfig(profile="tiny", collect_laps=2, recovery_std=0.1,
                       epochs={"gps": 1, "left": 1, "right": 1}, laps=1, corrupted_trials=1,
                       ensemble_trials=1, laps_per_shard=1, start_offset=[0.3, 0.2],
                       random_track=TINY_OVALS, ensemble_scenario=PAPER_SHORT, **overrides)


@pytest.fixture(scope="module")
def study_dir(tmp_path_factory, small):
    out = tmp_path_factory.mktemp("study")
    reproduce(out, tiny_study(), small, progress=False)
    return out


@pytest.mark.slow
def test_study_writes_every_stage_and_the_report(study_dir):
    settings = json.loads((study_dir / "data" / "manifest.json").read_text())["settings"]
    assert (settings["laps_per_shard"], settings["start_offset"]) == (1, [0.3, 0.2])
    assert settings["random_track"] == TINY_OVALS
    assert load_checkpoint(study_dir / "models" / "gps" / "checkpoint.pt")["spec"]["track"] \
        == "input"
    for learner in ("gps", "left", "right"):
        assert (study_dir / "models" / learner / "metrics.json").exists()
    names = [r.name for r in planned_runs(tiny_study())]
    assert len(names) == 3 + 3 + 2 + 1
    for name in names:
        assert json.loads((study_dir / "runs" / name / "summary.json").read_text())
    results = json.loads((study_dir / "results.json").read_text())
    assert set(results["experiments"]) == {"1", "2", "3", "4"}
    report = (study_dir / "report.md").read_text()
    headings = dict(re.findall(r"## Experiment (\d): .* pass: \*\*(yes|no)\*\*", report))
    assert headings == {k: "yes" if e["pass"] else "no"
                        for k, e in results["experiments"].items()}
    assert "Table I" in report and "on the paper_short schedule" in report
    assert results["experiments"]["4"]["laps_target"] == 5  # The study's schedule's laps.
    # The pass rules hold of these runs (the rules themselves: test_pass_rules below).
    assert results["experiments"]["1"]["pass"] == all(
        not row["crashed"] and row["laps"] == 1
        for row in results["experiments"]["1"]["rows"].values())
    assert (study_dir / "usage.png").stat().st_size > 0
    assert (study_dir / "runs" / "ensemble_paper_0" / "replay.html").stat().st_size > 0


@pytest.mark.slow
def test_rerun_resumes_without_driving_again(study_dir, small):
    summary = study_dir / "runs" / "alone_clean_gps" / "summary.json"
    before = summary.stat().st_mtime_ns
    checkpoint = study_dir / "models" / "left" / "checkpoint.pt"
    checkpoint_before = checkpoint.stat().st_mtime_ns
    reproduce(study_dir, tiny_study(), small, progress=False)
    assert summary.stat().st_mtime_ns == before
    assert checkpoint.stat().st_mtime_ns == checkpoint_before
    # A run without its summary (interrupted) is driven again.
    summary.unlink()
    reproduce(study_dir, tiny_study(), small, progress=False)
    assert summary.exists()


@pytest.mark.slow
def test_drives_in_worker_processes_repeat_the_drives_in_this_one(study_dir, small):
    """Each drive is seeded by its run: two spawned workers (one thread each) drive what this
    process drove."""
    names = ["alone_clean_gps", "ensemble_paper_0"]
    before = {n: json.loads((study_dir / "runs" / n / "summary.json").read_text()) for n in names}
    for name in names:
        (study_dir / "runs" / name / "summary.json").unlink()
    reproduce(study_dir, tiny_study(), small, progress=False, workers=2)
    for name in names:
        after = json.loads((study_dir / "runs" / name / "summary.json").read_text())
        for key in ("laps_completed", "crashed", "rms_lateral_error_m", "usage", "switches"):
            assert after.get(key) == before[name].get(key), (name, key)
    assert "usage" in after  # The ensemble's.


@pytest.mark.slow
def test_ship_keeps_weights_and_provenance_only(study_dir, tmp_path):
    ship(study_dir, tmp_path)
    state = load_checkpoint(tmp_path / "gps" / "checkpoint.pt")
    assert "optimizer" not in state and state["epoch"] == 1 and state["sensor"] == "gps"
    load_policy(tmp_path / "left" / "checkpoint.pt")
    for learner in ("gps", "left", "right"):  # What the fail-safe and the density gate need.
        for name in ("calibration.json", "density.npz"):
            assert ((tmp_path / learner / name).read_bytes()
                    == (study_dir / "models" / learner / name).read_bytes())
    provenance = json.loads((tmp_path / "provenance.json").read_text())
    assert len(provenance["dataset_manifest_sha256"]) == 64
    assert provenance["learners"]["gps"]["seed"] == 0
    assert "ebnn-drake reproduce" in provenance["command"]
    assert "Table I" in (tmp_path / "study_report.md").read_text()


def drive_summary(laps, crashed=False, lap_time=10.0, rms=0.02, usage=None):
    return {"laps_completed": laps, "laps_target": laps + crashed, "crashed": crashed,
            "lap_times_s": [lap_time] * laps, "rms_lateral_error_m": rms,
            "mean_speed_mps": 5.0, "realtime_factor": 2.0, "switches": 3,
            "usage": usage or {"overall": {"gps": 100.0}, "blocks": []}}


def block(faulted, ticks, gps, left, right):
    return {"faulted": faulted, "ticks": ticks,
            "usage": {"gps": gps, "left": left, "right": right, "fail_safe": 0.0}}


PAPER_BLOCKS = {"overall": {}, "blocks": [
    block([], 100, 80.0, 10.0, 10.0), block(["gps"], 50, 10.0, 50.0, 40.0),
    block([], 100, 82.0, 9.0, 9.0), block(["left"], 50, 90.0, 2.0, 8.0),
    block([], 100, 80.0, 10.0, 10.0), block(["left", "right"], 50, 96.0, 2.0, 2.0)]}


def passing_runs(study):
    """Summaries of every run of ``study`` that pass their experiment, by run name."""
    runs = {}
    for run in planned_runs(study):
        if run.experiment == 2:  # A crash in the lap after the corruption (laps 4 done).
            runs[run.name] = drive_summary(4, crashed=True)
        elif run.experiment == 4:
            runs[run.name] = drive_summary(17, usage=PAPER_BLOCKS)
        else:
            runs[run.name] = drive_summary(study.laps)
    return runs


def with_trials(runs, learner, crash_laps):
    """Experiment 2 for ``learner``: its trials crash with these laps completed (None: no
    crash, all 6 laps)."""
    for t, laps in enumerate(crash_laps):
        runs[f"alone_corrupted_{learner}_{t}"] = (drive_summary(6) if laps is None
                                                  else drive_summary(laps, crashed=True))


CHANGES = {  # A change to the passing runs -> the experiment that fails.
    "a learner one lap short": ("1", lambda r: r.update(alone_clean_left=drive_summary(2))),
    "a learner crashing clean": ("1", lambda r: r.update(
        alone_clean_gps=drive_summary(3, crashed=True))),
    "8 of 10 prompt crashes": ("2", lambda r: with_trials(r, "right", [4] * 8 + [None] * 2)),
    "crashes before the corruption": ("2", lambda r: with_trials(r, "gps", [3] * 2 + [4] * 8)),
    "crashes two laps late": ("2", lambda r: with_trials(r, "left", [6] * 2 + [5] * 8)),
    "laps 12% slower than the expert": ("3", lambda r: r.update(
        ensemble_clean=drive_summary(3, lap_time=11.2))),
    "2.1x the expert's lateral error": ("3", lambda r: r.update(
        ensemble_clean=drive_summary(3, rms=0.042))),
    "a crash on the paper schedule": ("4", lambda r: r.update(
        ensemble_paper_1=drive_summary(16, crashed=True, usage=PAPER_BLOCKS))),
    "the GPS used more under its fault": ("4", lambda r: [r.update({name: drive_summary(
        17, usage={"overall": {}, "blocks": [b if b["faulted"] != ["gps"] else
                                             block(["gps"], 50, 90.0, 5.0, 5.0)
                                             for b in PAPER_BLOCKS["blocks"]]})})
        for name in ("ensemble_paper_0", "ensemble_paper_1")]),
}


@pytest.mark.parametrize("change", [None, *CHANGES])
def test_pass_rules(tmp_path, change):
    """Each experiment passes on runs at the edge of its rules (9 of 10 prompt crashes, laps
    9% slower, 2x the lateral error) and fails on the change that breaks one."""
    study = StudyConfig(laps=3, corrupted_trials=10, ensemble_trials=2)
    runs = passing_runs(study)
    with_trials(runs, "gps", [4] * 8 + [5] + [None])  # 9 prompt crashes of 10: a pass.
    runs["ensemble_clean"] = drive_summary(3, lap_time=10.9, rms=0.04)
    failing = None
    if change is not None:
        failing, apply = CHANGES[change]
        apply(runs)
    for name, summary in runs.items():
        (tmp_path / "runs" / name).mkdir(parents=True)
        write_json(tmp_path / "runs" / name / "summary.json", summary)
    results = evaluate(tmp_path, planned_runs(study), tmp_path / "models", study)
    assert {k: e["pass"] for k, e in results["experiments"].items()} == {
        k: k != failing for k in ("1", "2", "3", "4")}


def test_usage_table_weights_blocks_by_ticks():
    trial = {"usage": {"blocks": [block([], 100, 80.0, 10.0, 10.0),
                                  block(["gps"], 50, 10.0, 50.0, 40.0),
                                  block([], 300, 60.0, 20.0, 20.0)]}}
    table = usage_table([trial])
    assert table["clean"]["gps"] == pytest.approx(65.0)  # (80 * 100 + 60 * 300) / 400
    assert table["GPS noise"] == {"gps": 10.0, "left": 50.0, "right": 40.0, "fail_safe": 0.0}


def test_a_drop_is_judged_against_the_spread_of_the_clean_blocks():
    """Shown below the clean blocks' prediction interval, reversed above it, and neither
    inside it (a learner that barely drives) or with one clean block (no spread known)."""
    trial = {"usage": {"blocks": [block([], 100, 80.0, 3.0, 17.0),
                                  block(["gps"], 50, 10.0, 50.0, 40.0),
                                  block([], 100, 82.0, 1.0, 17.0),
                                  block(["left", "right"], 50, 85.0, 2.5, 30.0),
                                  block([], 100, 78.0, 2.0, 20.0)]}}
    drops = usage_drops([trial])
    assert {k: d["verdict"] for k, d in drops.items()} == {
        "gps in GPS noise": "shown", "left in both cameras": "within the clean spread",
        "right in both cameras": "reversed"}
    gps = drops["gps in GPS noise"]
    # Mean 80, s = 2, t(0.975, 2) = 4.303, sqrt(1 + 1/3): +- 9.94.
    assert gps["clean"] == [80.0, 82.0, 78.0] and gps["interval"] == [70.06, 89.94]
    one_clean = {"usage": {"blocks": trial["usage"]["blocks"][:2]}}
    assert usage_drops([one_clean])["gps in GPS noise"]["verdict"] == "within the clean spread"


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


def test_the_default_learners_study_is_the_many_ovals_campaigns_recipe():
    """docs/results/many_ovals/study.yaml makes `reproduce` collect what the many_ovals
    campaign trained the default learners on."""
    from pathlib import Path

    from ebnn_drake.campaign import load_spec
    from ebnn_drake.study import load_study_config

    study = load_study_config(Path(__file__).parents[1] / "docs/results/many_ovals/study.yaml")
    data = next(s for s in load_spec("many_ovals").learner_sets if s.seeds).dataset
    assert (study.random_track, study.collect_laps, study.laps_per_shard, study.recovery_std,
            study.random_start, study.start_offset) == (
        data.random_track, data.laps, data.laps_per_shard, data.recovery_std,
        data.random_start, data.start_offset)
    assert StudyConfig().random_track == []  # Plain `reproduce`: the paper's one oval.
