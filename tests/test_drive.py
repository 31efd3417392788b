"""The drive command end to end: outputs, and the errors a user can hit."""

import json
import subprocess
import sys

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from ebnn_drake import builder as b
from ebnn_drake.cli import main
from ebnn_drake.run import drive
from ebnn_drake.simulation import DriveError, simulate


def test_expert_drive_writes_every_output(small, tmp_path):
    summary = drive(small, "expert", laps=1, out_dir=tmp_path, progress=False)
    assert summary["laps_completed"] == 1 and not summary["crashed"]
    assert summary["crash_time_s"] is None and len(summary["lap_times_s"]) == 1
    assert summary["rms_lateral_error_m"] < 0.25 and summary["realtime_factor"] > 0
    assert summary["track"] == {"straight_length_m": 6.0, "radius_m": 5.0, "width_m": 3.0}
    assert json.loads((tmp_path / "summary.json").read_text()) == summary
    log = np.load(tmp_path / "log.npz")
    ticks = len(log["time"])
    np.testing.assert_allclose(np.diff(log["time"]), 0.05)
    for name, width in (("state", 7), ("gps", 7), ("control", 2), ("gps_fault_present", 1),
                        ("left_fault_present", 1), ("gps_fault", 2)):
        assert log[name].shape == (ticks, width), name
    assert np.all(np.abs(log["control"][:-1]) <= 1.0) and np.isnan(log["control"][-1]).all()
    assert (tmp_path / "trajectory.png").stat().st_size > 10_000
    html = (tmp_path / "replay.html").read_text()
    assert "<html" in html.lower() and "meshcat" in html.lower()


def test_non_finite_control_names_its_producer(small):
    builder = DiagramBuilder()
    world = b.add_world(builder, small)
    bad = builder.AddNamedSystem("broken_controller", ConstantVectorSource([np.nan, 0.2]))
    b.connect_controller(builder, world, bad.get_output_port())
    with pytest.raises(DriveError, match="broken_controller"):
        simulate(builder.Build(), world, laps=1, progress=False)


@pytest.mark.parametrize("yaml_text, args, match", [
    (None, ["--scenario", "no_such"], "unknown scenario 'no_such'"),
    ("track: {radius_m: 6\n", [], "invalid config"),
    ("track: {radius_m: 6.0, banking: 3}\n", [], "banking"),
    ("track: {width_m: -2.0}\n", [], "track.width_m must be a positive number"),
    (None, ["--controller", "autopilot"], "unknown controller"),
])
def test_bad_input_is_one_line_and_exit_code_2(tmp_path, capsys, yaml_text, args, match):
    if yaml_text is not None:
        (tmp_path / "c.yaml").write_text(yaml_text)
        args = [*args, "--config", str(tmp_path / "c.yaml")]
    assert main(["drive", "--out", str(tmp_path / "out"), *args]) == 2
    err = capsys.readouterr().err.strip()
    assert match in err and len(err.splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_console_script_error_has_no_traceback(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "ebnn_drake.cli", "drive", "--scenario", "nope", "--out",
         str(tmp_path)], check=False, capture_output=True, text=True)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr and "unknown scenario" in result.stderr


@pytest.mark.parametrize("inference", ["torch", "onnx"])
def test_a_learner_drives_with_the_shipped_weights_when_no_models_are_given(tmp_path,
                                                                            inference):
    assert main(["drive", "--controller", "gps", "--laps", "1", "--out", str(tmp_path),
                 "--no-replay", "--inference", inference]) == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["controller"] == "gps" and summary["laps_completed"] == 1


def test_the_many_oval_gps_learner_drives_an_oval_it_never_saw(tmp_path):
    """shipped/cpu_ovals (trained on 100 drawn ovals) reads the world's oval: a lap of the
    tight oval (10 m straights, 4.5 m radius), which the default learners leave in its first
    turn (docs/results/many_ovals)."""
    config = tmp_path / "tight.yaml"
    config.write_text("track: {straight_length_m: 10.0, radius_m: 4.5}\n")
    assert main(["drive", "--controller", "gps", "--models", "shipped/cpu_ovals", "--laps",
                 "1", "--config", str(config), "--out", str(tmp_path / "out"),
                 "--no-replay"]) == 0
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["laps_completed"] == 1 and not summary["crashed"]


def test_an_unknown_shipped_set_names_the_shipped_ones(tmp_path, capsys):
    assert main(["drive", "--controller", "gps", "--models", "shipped/nope", "--laps", "1",
                 "--out", str(tmp_path), "--no-replay"]) == 2
    assert "cpu_ovals" in capsys.readouterr().err
