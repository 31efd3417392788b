"""ebnn-drake campaign on a tiny spec: real collect, train and drives as Ray tasks, killed and
resumed; a Ray cluster on the loopback by --address; bad specs; the metrics' arithmetic."""

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from sklearn.metrics import roc_auc_score

from ebnn_drake.campaign import _from_dict, load_spec, plan, run_campaign
from ebnn_drake.campaign_metrics import (
    bootstrap_weights,
    detection_ticks,
    drive_metrics,
    estimate,
    pooled_auroc,
    pooled_ratio,
    weighted_median,
)
from ebnn_drake.campaign_report import _detection, table_i_drops
from ebnn_drake.cli import main
from ebnn_drake.config import ConfigError
from ebnn_drake.faults import CameraFault, GpsFault
from ebnn_drake.learning.checkpoint import load_models
from ebnn_drake.systems.min_variance_selector import SelectorConfig

SCENARIO = """name: short_faults
laps: 1
windows:
  - {sensor: gps, fault: jump, start: 3, end: 7, unit: seconds, probability: 1.0}
  - {sensor: left, fault: bars, start: 8, end: 12, unit: seconds, probability: 0.7}
"""


def write_spec(tmp, drives=None, sets=None):
    (tmp / "short.yaml").write_text(SCENARIO)
    sets = sets or f"""
  - {{name: shipped, models: shipped}}
  - name: tiny
    seeds: [0]
    profile: tiny
    dataset: {{path: {tmp}/data, laps: 2, laps_per_shard: 1}}
    train: {{epochs: 1, check_frames: 50}}"""
    drives = drives or f"""
  - name: mix
    learner_sets: [shipped]
    scenarios: [clean, {tmp}/short.yaml]
    seeds: [0, 1]
    laps: 1
  - name: alone
    learner_sets: [tiny]
    controllers: [gps]
    scenarios: [{tmp}/short.yaml]
    seeds: [0]
    laps: 1"""
    spec = tmp / "spec.yaml"
    spec.write_text(f"name: tiny\nbootstrap_resamples: 200\nlearner_sets:{sets}\n"
                    f"drives:{drives}\n")
    return spec


def ray_processes():
    out = subprocess.run(["pgrep", "-f", "raylet|gcs_server"], capture_output=True, text=True, check=False)
    return set(out.stdout.split())


def results_of(out):
    return {p: p.stat().st_mtime_ns for p in Path(out).glob("drives/**/result.json")}


def test_killed_campaign_resumes_without_rerunning_finished_tasks(tmp_path):
    spec, out = write_spec(tmp_path), tmp_path / "out"
    before = ray_processes()
    command = [sys.executable, "-m", "ebnn_drake.cli", "campaign", "--spec", str(spec),
               "--out", str(out), "--workers", "2"]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               start_new_session=True)
    deadline = time.time() + 600
    while not results_of(out) and time.time() < deadline and process.poll() is None:
        time.sleep(0.5)
    process.send_signal(signal.SIGINT)
    try:
        assert process.wait(timeout=120) == 130, process.stderr.read()
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
    finished = results_of(out)
    assert 1 <= len(finished) < 5, "the kill should land mid-way"
    assert ray_processes() <= before, "the interrupted campaign left Ray running"
    interrupted = json.loads((out / "invocations.json").read_text())
    assert [i.get("interrupted") for i in interrupted] == [True]
    assert interrupted[0]["wall_time_s"] > 0

    campaign = run_campaign(load_spec(spec), out, workers=2, progress=False)
    assert ray_processes() <= before
    assert campaign["errors"] == []
    assert campaign["tasks"]["drives_done"] == 5
    assert campaign["wall_time_s"]["all_runs"] > campaign["wall_time_s"]["this_run"]
    assert all(results_of(out)[p] == mtime for p, mtime in finished.items())
    metrics = out / "models" / "tiny_s0" / "gps" / "metrics.json"
    trained, done = metrics.stat().st_mtime_ns, results_of(out)
    rerun = run_campaign(load_spec(spec), out, workers=2, progress=False)
    assert metrics.stat().st_mtime_ns == trained and results_of(out) == done
    assert rerun["tasks"]["drives_done"] == 5
    assert not any(c["ran_otherwise"] or c["ran_with_unrecorded"] for c in rerun["conditions"])
    assert "other than this plan's" not in (out / "campaign.md").read_text()
    # A drive that ran with another monitor setting than the plan's now says so.
    result_path = next(p for p in done if "ensemble" in str(p))
    result = json.loads(result_path.read_text())
    result["ran_with"]["selector"]["monitors"]["gps_reacquire_ticks"] = 0
    result_path.write_text(json.dumps(result))
    report = run_campaign(load_spec(spec), out, workers=2, progress=False, run=False)
    assert sum(c["ran_otherwise"] for c in report["conditions"]) == 1
    assert "**1 drives ran with a selector or config other than this plan's**" in (
        out / "campaign.md").read_text()

    by_scenario = {(c["grid"], c["scenario"]): c for c in campaign["conditions"]}
    faulted = by_scenario[("mix", "short_faults")]
    assert faulted["drives"] == 2 and faulted["learner_sets"] == ["shipped"]
    gps = next(d for d in faulted["detection"] if d["learner"] == "gps")
    assert gps["fault"] == "jump" and gps["positive_ticks"] > 100
    # The shipped GPS net sees a fix metres off the track: a near-perfect detector.
    assert gps["auroc"]["variance"]["mean"] > 0.95
    # The ensemble logs <learner>_trusted. At most the variance's: after a jumped fix the GPS
    # monitor keeps the sensor suspect until the stream returns, a clean tick or two too.
    assert 0.9 < gps["auroc"]["selector"]["mean"] <= gps["auroc"]["variance"]["mean"] + 0.01
    assert gps["windows"] == 2
    # Table I's lap blocks need lap-indexed windows; these are in seconds.
    assert "table_i" not in faulted and "false_switches_per_min" in faulted
    assert set(by_scenario[("mix", "clean")]["table_i"]) == {"clean"}
    alone = by_scenario[("alone", "short_faults")]
    assert "table_i" not in alone and alone["drives"] == 1
    report = (out / "campaign.md").read_text()
    for text in ("## Fault detection", "## Table I", "tiny_s0", "roc_mix.png",
                 "## Survival criteria"):
        assert text in report
    # A detection row names its condition: one fault can be in several scenarios and selectors.
    assert f"| {faulted['scenario']} | {faulted['selector']} | gps | jump |" in report
    survival = campaign["survival_criteria"]
    crashes = sum(c.get("crashes", 0) for c in campaign["conditions"]
                  if c["controller"] == "ensemble")
    assert survival["drives"][0]["value"].startswith(f"{crashes} of ")
    assert [(r["learner"], r["fault"], r["score"]) for r in survival["detection"]] == [
        ("gps", "jump", "selector"), ("left", "bars", "selector")]
    # The same drives as an ablation's: checked apart from the spec's own (which has none).
    spec.write_text(spec.read_text().replace("  - name: mix\n",
                                             "  - name: mix\n    variant: ablation\n"))
    apart = run_campaign(load_spec(spec), out, workers=2, progress=False, run=False)
    assert apart["survival_criteria"] is None
    assert list(apart["survival_criteria_by_variant"]) == ["ablation"]
    assert apart["survival_criteria_by_variant"]["ablation"]["drives"] == survival["drives"]
    assert "## Survival criteria of `ablation`" in (out / "campaign.md").read_text()
    for figure in ("roc_mix.png", "table_i_mix_shipped_ensemble_clean_min_variance.png",
                   "trajectory_mix_shipped_ensemble_clean_min_variance.png"):
        assert (out / figure).stat().st_size > 10_000
    written = json.loads((out / "campaign.json").read_text())
    assert written["tasks"]["total"] == 9
    assert written["packages"]["numpy"] == np.__version__  # What its float rounding ran on.
    # The set it trained, shipped as the package's sets are (python -m ebnn_drake.weights).
    shipped = tmp_path / "shipped_tiny"
    subprocess.run([sys.executable, "-m", "ebnn_drake.weights", str(out), "tiny_s0",
                    str(shipped), str(spec)], check=True, capture_output=True)
    provenance = json.loads((shipped / "provenance.json").read_text())
    assert provenance["learner_set"] == "tiny_s0" and provenance["learners"]["gps"]["seed"] == 0
    assert str(spec) in provenance["command"] and load_models(shipped, ["gps"])["gps"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_campaign_on_a_loopback_ray_cluster_by_address(tmp_path):
    # A set whose dataset has a corrupt manifest: the collection fails, its training and drive
    # are recorded as not run, and the shipped set's drive still runs.
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "manifest.json").write_text("{not json")
    spec = write_spec(tmp_path, sets=f"""
  - {{name: shipped, models: shipped}}
  - {{name: broken, seeds: [0], profile: tiny, learners: [gps], models: shipped,
     dataset: {{path: {tmp_path}/data, laps: 1}}}}""", drives="""
  - {name: one, scenarios: [clean], seeds: [3], laps: 1, replay: false}""")
    before = ray_processes()
    port = free_port()
    ray = Path(sys.executable).with_name("ray")
    head = subprocess.Popen(
        [str(ray), "start", "--head", "--block", f"--port={port}", "--node-ip-address=127.0.0.1",
         "--num-cpus=1", "--include-dashboard=false", "--disable-usage-stats"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.time() + 60
        while time.time() < deadline:
            with socket.socket() as s:
                if s.connect_ex(("127.0.0.1", port)) == 0:
                    break
            time.sleep(0.5)
        assert main(["campaign", "--spec", str(spec), "--out", str(tmp_path / "out"),
                     "--address", f"127.0.0.1:{port}"]) == 1
        result = json.loads(next((tmp_path / "out").glob("drives/**/result.json")).read_text())
        errors = json.loads((tmp_path / "out" / "campaign.json").read_text())["errors"]
        assert sorted(e["task"] for e in errors) == [
            f"collect {tmp_path}/data", "drives/one/broken_s0/ensemble_clean_min_variance_s3",
            "models/broken_s0/gps"]
        assert "dependency" in next(e for e in errors if e["task"] == "models/broken_s0/gps")[
            "error"]
        assert result["seed"] == 3 and result["laps_completed"] == 1
        assert head.poll() is None, "the campaign must not stop a cluster it did not start"
    finally:
        os.killpg(head.pid, signal.SIGTERM)
        head.wait(timeout=60)
    deadline = time.time() + 30
    while not ray_processes() <= before and time.time() < deadline:
        time.sleep(0.5)
    assert ray_processes() <= before


@pytest.mark.parametrize("change, message", [
    ("learner_sets:\n  - {name: a, models: shipped, colour: red}", "colour"),
    ("learner_sets:\n  - {name: a, models: /no/such/dir}", "/no/such/dir"),
    ("drives:\n  - {name: d, scenarios: [nowhere], seeds: [0]}", "nowhere"),
    ("drives:\n  - {name: d, scenarios: [clean], seeds: []}", "no drive seeds"),
    ("drives:\n  - {name: d, controllers: [autopilot], seeds: [0]}", "autopilot"),
])
def test_a_bad_spec_is_a_one_line_error_before_any_task(tmp_path, capsys, change, message):
    good = {"learner_sets": "learner_sets:\n  - {name: a, models: shipped}",
            "drives": "drives:\n  - {name: d, scenarios: [clean], seeds: [0]}"}
    good[change.split(":")[0]] = change
    spec = tmp_path / "bad.yaml"
    spec.write_text("\n".join(good.values()) + "\n")
    assert main(["campaign", "--spec", str(spec), "--out", str(tmp_path / "out")]) == 2
    error = capsys.readouterr().err.strip()
    assert message in error and len(error.splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_the_shipped_specs_plan(tmp_path, monkeypatch):
    paper = plan(load_spec("paper"), "runs/x")
    drives = [t for t in paper.tasks.values() if t.kind == "drive"]
    assert len(paper.sets) == 3 and len(drives) == 3 * 5 + 3 * 3 + 3 * 3 * 3
    assert {c["group"] for c in paper.conditions} == {"paper"}
    # The default learners' three shipped training seeds: nothing to train.
    assert [p["gps"].parent.name for p in paper.sets.values()] == [
        "cpu_ovals", "cpu_ovals_s1", "cpu_ovals_s2"] and len(drives) == len(paper.tasks)
    order = paper.submission_order(paper.tasks.values())
    grids = [t.args["grid"] for t in order if t.set == "shipped"]
    assert grids == sorted(grids, key=["paper", "alone_clean", "alone_corrupted"].index)
    # Set after set (trainings, then drives grid after grid), so each set completes early.
    many = plan(load_spec("many_ovals"), "runs/x")
    order = many.submission_order(many.tasks.values())
    assert order[0].kind == "collect" and order[-1].set == "shipped"
    sets = [t.set for t in order[1:]]
    assert sets == sorted(sets, key=list(many.sets).index)
    for name in many.sets:
        kinds = [t.kind for t in order if t.set == name]
        assert kinds == sorted(kinds, key=["train", "drive"].index)
    # The ablations' baseline: the shipped training seeds 0, 1 and 2.
    monkeypatch.chdir(tmp_path)
    ablations = plan(load_spec("ablations"), "out")
    groups = {c["group"] for c in ablations.conditions}
    assert {"baseline", "gps_deep_ensemble", "cam_bounded_log_var"} <= groups
    assert [n for n, g in ablations.group_of.items() if g == "baseline"] == [
        "baseline_s0", "baseline_s1", "baseline_s2"]
    assert ablations.sets["baseline_s2"]["gps"].parent.name == "cpu_s2"
    trains = [t for t in ablations.tasks.values() if t.kind == "train"]
    # Six GPS variants of 3 seeds, six camera variants of both cameras, the two data variants
    # of all three learners.
    assert len(trains) == 6 * 3 + 6 * 2 + 3 + 3
    wide = [t for t in trains if t.set == "cam_width_1_8_s0"]
    assert [t.args["options"]["camera_width"] for t in wide] == [0.125, 0.125]
    # Every fault type on every sensor, p = 1 and 0.7, with the default selector (the density
    # gate and the monitors on) and without them, and the mild severities; and the two
    # runtimes side by side; clean laps; on the default learners.
    matrix = plan(load_spec("fault_matrix"), "out")
    assert len(matrix.tasks) == (17 + 8) * 2 * 2 * 3 + 17 * 3 + 3
    assert load_spec("fault_matrix").learner_sets[0].models == "shipped"
    for task in matrix.tasks.values():
        selector = _from_dict(SelectorConfig, task.args["selector"])  # As a drive reads it.
        flags = not task.args["grid"].endswith("_no_flags")
        assert (selector.density_gate, selector.monitors.enabled) == (flags, flags)
        assert selector.validate().fail_safe == "calibrated"
    onnx = plan(load_spec("onnx_check"), "out")
    assert {t.args["config"]["inference"] for t in onnx.tasks.values()} == {"torch", "onnx"}
    with pytest.raises(ConfigError, match="no campaign spec"):
        load_spec("no_such_spec")


# --- Metrics on hand-made logs ---------------------------------------------------------------

def fake_log(selected, gps_code, gps_present):
    n = len(selected)
    zeros = np.zeros((n, 1))
    arrays = {"time": np.arange(n) * 0.05, "selected": np.array(selected, float)[:, None],
              "gps_fault": np.array(gps_code, float)[:, None],
              "gps_fault_present": np.array(gps_present, float)[:, None],
              "left_fault": zeros, "left_fault_present": zeros,
              "right_fault": zeros, "right_fault_present": zeros, "frenet": np.zeros((n, 3))}
    for learner in ("gps", "left", "right"):
        for part in ("variance", "epistemic", "aleatoric"):
            arrays[f"{learner}_{part}"] = np.ones((n, 2))
    return arrays


def fake_summary():
    return {"lap_times_s": [10.0], "laps_completed": 1, "laps_target": 1, "crashed": False,
            "crash_time_s": None, "rms_lateral_error_m": 0.1, "realtime_factor": 2.0,
            "usage": {"blocks": []}}


def test_drive_metrics_latency_time_on_corrupted_and_false_switches():
    jump = int(GpsFault.JUMP)
    # Ticks 0-3 clean (one switch 0 -> 1 -> 0), a GPS window over ticks 4-9 with the GPS
    # learner (0) driving at its onset and leaving after 2 ticks; the last row is never counted.
    selected = [0, 1, 0, 0, 0, 0, 2, 2, 0, 2, 0, 0, 0]
    codes = [0, 0, 0, 0, jump, jump, jump, jump, jump, jump, 0, 0, 0]
    present = [0, 0, 0, 0, 1, 1, 1, 0, 1, 1, 0, 0, 0]
    m = drive_metrics(fake_log(selected, codes, present), fake_summary(), SelectorConfig())
    assert m["windows"] == [{"learner": "gps", "fault": "jump", "onset_tick": 4, "ticks": 6,
                             "driving_at_onset": True, "latency_ticks": 2}]
    # Tick 7, in the window with the intermittent fault absent, is neither faulted nor clean.
    assert m["corrupted"] == {"gps": {"jump": {"faulted": 5, "driven": 3, "immaterial": 1}}}
    assert m["clean_ticks"] == 6 and m["clean_switches"] == 2  # 0->1, 1->0; not across the window.
    assert m["ticks"] == 12 and m["fail_safe_ticks"] == 0
    assert m["fail_safe_max_abs_lateral_m"] is None


def test_drive_metrics_say_how_far_off_the_line_the_fail_safe_stop_went():
    selected = [0, 0, -1, -1, -1, 0, 0]
    arrays = fake_log(selected, [0] * 7, [0] * 7)
    arrays["frenet"][:, 1] = [0.9, 0.1, -0.2, -0.6, -0.4, 0.0, -2.0]  # The last row: never.
    m = drive_metrics(arrays, fake_summary(), SelectorConfig())
    assert m["fail_safe_ticks"] == 3 and m["fail_safe_max_abs_lateral_m"] == pytest.approx(0.6)
    assert m["grip_braked_ticks"] == 0  # Nothing logged the grip check.
    # The grip check's brake counts where a learner drove (under the stop it is the stop).
    arrays["too_fast"] = np.array([1, 1, 1, 0, 0, 1, 1], float)[:, None]
    assert drive_metrics(arrays, fake_summary(), SelectorConfig())["grip_braked_ticks"] == 3


def test_a_stop_without_a_fault_has_no_onset_to_count_from():
    # The departure monitor stops a car in a clean drive: stopped safely, no onset.
    summary = {**fake_summary(), "stopped_safely": True, "stopped_at_s": 0.2}
    m = drive_metrics(fake_log([0, 0, -1, -1, -1], [0] * 5, [0] * 5), summary, SelectorConfig())
    assert m["stopped_safely"] and m["stop_after_onset_s"] is None
    jump = int(GpsFault.JUMP)
    m = drive_metrics(fake_log([0, 0, -1, -1, -1], [0, jump, jump, jump, 0], [0, 1, 1, 1, 0]),
                      summary, SelectorConfig())
    assert m["stop_after_onset_s"] == pytest.approx(0.15)  # From the window's first tick.


def test_only_material_ticks_count_as_faulted():
    freeze = int(GpsFault.FREEZE)
    # A freeze over ticks 4-9 whose first two faulted ticks do not yet move the fix beyond
    # the noise (deviation <= 4 sigmas): the onset is tick 6, where the GPS learner drives.
    selected = [0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0]
    codes = [0, 0, 0, 0, freeze, freeze, freeze, freeze, freeze, freeze, 0, 0, 0]
    arrays = fake_log(selected, codes, [c > 0 for c in codes])
    arrays["gps_fault_deviation"] = np.array([0, 0, 0, 0, 1, 4, 9, 50, 80, 99, 0, 0, 0],
                                             float)[:, None]
    arrays["gps_variance"][:, 0] = np.arange(13)  # Ranks the ticks: a perfect detector...
    arrays["gps_variance"][5, 0] = 100.0  # ...but for an immaterial tick, which is left out.
    m = drive_metrics(arrays, fake_summary(), SelectorConfig())
    assert m["windows"] == [{"learner": "gps", "fault": "freeze", "onset_tick": 6, "ticks": 4,
                             "driving_at_onset": True, "latency_ticks": 1}]
    assert m["corrupted"]["gps"] == {"freeze": {"faulted": 4, "driven": 1, "immaterial": 2}}
    ticks = detection_ticks(arrays, "steer")["gps"]
    assert ticks["fault"][:10].tolist() == [0, 0, 0, 0, -1, -1, freeze, freeze, freeze, freeze]
    keep = ticks["fault"] >= 0
    labels = ticks["fault"][keep] > 0
    auroc = pooled_auroc(labels, ticks["variance"][keep], np.zeros(keep.sum(), int))
    assert auroc(np.ones(1)) < 1.0  # Ticks 10, 11 (clean) outrank the fault: not perfect...
    assert roc_auc_score(labels, ticks["variance"][keep]) == pytest.approx(auroc(np.ones(1)))


def test_the_selector_score_is_the_variance_where_trusted_and_the_largest_where_passed_over():
    arrays = fake_log([0] * 6, [0] * 6, [0] * 6)
    arrays["gps_variance"][:, 0] = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
    arrays["gps_trusted"] = np.array([1, 0, 1, 0, 1, 1], float)[:, None]
    ticks = detection_ticks(arrays, "steer")["gps"]
    big = np.finfo(float).max
    assert ticks["selector"].tolist() == [1.0, big, 3.0, big, 5.0]
    assert "selector" not in detection_ticks(fake_log([0] * 6, [0] * 6, [0] * 6), "steer")["gps"]


def test_the_cross_check_score_is_its_logged_disagreement_where_it_ran():
    arrays = fake_log([0] * 4, [0] * 4, [0] * 4)
    assert "cross_check" not in detection_ticks(arrays, "steer")["gps"]
    arrays["gps_disagreement"] = np.array([0.0, 3.5, np.inf, 1.0])[:, None]
    assert detection_ticks(arrays, "steer")["gps"]["cross_check"].tolist() == [
        0.0, 3.5, np.finfo(float).max]


def test_the_selector_score_errors_say_where_its_false_alarms_fell():
    jump = int(GpsFault.JUMP)
    # A GPS jump window over ticks 3-6 (absent on tick 4), the car standing on ticks 0-1; the
    # GPS learner passed over on ticks 1 (standing), 3, 4, 6 (the window), 7, 8 (after it),
    # and trusted on tick 5 (a miss) and everywhere else.
    codes = [0, 0, 0, jump, jump, jump, jump, 0, 0, 0, 0, 0, 0]
    present = [0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 0, 0, 0]
    arrays = fake_log([0] * 13, codes, present)
    arrays["gps_trusted"] = np.array([1, 0, 1, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1], float)[:, None]
    arrays["state"] = np.zeros((13, 7))
    arrays["state"][2:, 4] = 5.0
    ticks = detection_ticks(arrays, "steer")["gps"]
    assert ticks["fault"].tolist() == [0, 0, 0, jump, -1, jump, jump, 0, 0, 0, 0, 0]
    assert ticks["standing"][:3].tolist() == [True, True, False]
    assert np.flatnonzero(ticks["after_window"]).tolist() == list(range(7, 12))
    errors = _detection([drive_metrics(arrays, fake_summary(), SelectorConfig())],
                        [{"gps": ticks}],
                        lambda statistic: {"mean": statistic(np.ones(1))})[0]
    errors = {k: v["mean"] for k, v in errors["selector_errors"].items()}
    # 8 clean ticks (0-2, 7-11), false alarms on 1, 7, 8; 3 material ticks, tick 5 missed.
    assert errors == pytest.approx({
        "missed_pct": 100 / 3, "false_alarm_pct": 300 / 8, "false_alarm_standing_pct": 100 / 8,
        "false_alarm_after_window_pct": 200 / 8})


def test_bootstrap_weights_resample_sets_then_drives():
    weights = bootstrap_weights([2, 3], 500, seed=1)
    assert weights.shape == (500, 5)
    per_set = np.stack([weights[:, :2].sum(1), weights[:, 2:].sum(1)], 1)
    # Two sets drawn per resample; a drawn set contributes as many drives as it has.
    assert set(map(tuple, per_set)) <= {(4, 0), (2, 3), (0, 6)}
    assert {(4, 0), (2, 3), (0, 6)} <= set(map(tuple, per_set))


def test_statistics_on_known_answers():
    w = np.ones(3)
    assert pooled_ratio([1, 2, 3], [2, 2, 2], 100)(w) == pytest.approx(100.0)
    assert weighted_median([5, 1, np.inf], [0, 1, 2])(w) == 5
    assert weighted_median([5, 1, np.inf], [0, 1, 2])(np.array([0, 3.0, 0])) == 1
    labels, scores = [0, 0, 1, 1], [0.1, 0.2, 0.3, 0.9]
    assert pooled_auroc(labels, scores, [0, 1, 0, 1])(np.ones(2)) == 1.0
    assert np.isnan(pooled_auroc(labels, scores, [0, 0, 0, 0])(np.array([0.0, 1.0])))
    rng = np.random.default_rng(0)
    labels, drive_of = rng.random(400) < 0.3, rng.integers(4, size=400)
    scores = np.round(rng.random(400) + labels, 1)  # With ties.
    assert pooled_auroc(labels, scores, drive_of)(np.ones(4)) == pytest.approx(
        roc_auc_score(labels, scores))
    weights = np.array([2.0, 0.0, 1.0, 1.0])
    assert pooled_auroc(labels, scores, drive_of)(weights) == pytest.approx(
        roc_auc_score(labels, scores, sample_weight=weights[drive_of]))
    e = estimate(pooled_ratio([1, 2], [1, 2]), bootstrap_weights([2], 200), 0.95)
    assert e == {"mean": 1.0, "low": 1.0, "high": 1.0, "n": 2}
    assert int(CameraFault.BARS) == 1


def test_table_i_drops_are_paired_within_each_drive():
    """Two learner sets whose left nets drive 2 % and 12 % of the clean ticks, each less under
    its fault: the sets' spread hides the drop between the blocks' means, the pairs show it."""
    def drive(clean_left, faulted_left, faulted_gps):
        return {"table_i": {"clean": {"gps": 80.0, "left": clean_left},
                            "left-camera noise": {"gps": 80.0, "left": faulted_left},
                            "GPS noise": {"gps": faulted_gps, "left": clean_left}}}
    drives = [drive(2.0, 1.0, 5.0), drive(2.5, 1.5, 90.0), drive(12.0, 10.0, 4.0),
              drive(11.0, 9.5, 85.0)]
    weights = bootstrap_weights([2, 2], 500, seed=0)
    drops = table_i_drops(drives, lambda s: estimate(s, weights, 0.95))
    assert set(drops) == {"gps in GPS noise", "left in left-camera noise"}
    left = drops["left in left-camera noise"]
    assert left["mean"] == pytest.approx(-1.375) and left["high"] < 0
    assert left["verdict"] == "shown"
    assert drops["gps in GPS noise"]["verdict"] == "not shown"  # -75, +10, -76, +5.
