import re

import numpy as np
import pytest

from ebnn_drake.faults import (
    BUILTIN_SCENARIOS,
    CameraFault,
    FaultWindow,
    GpsFault,
    Scenario,
    ScenarioError,
    fault_name,
    load_scenario,
)
from ebnn_drake.systems.fault_schedule import FaultSchedule


def outputs(schedule, laps, time_s=0.0):
    context = schedule.CreateDefaultContext()
    context.SetTime(time_s)
    schedule.GetInputPort("lap_progress").FixValue(context, [laps])
    return {s: schedule.GetOutputPort(f"{s}_fault").Eval(context).tolist()
            for s in ("gps", "left", "right")}


def test_paper_schedule_windows():
    schedule = FaultSchedule(load_scenario("paper"))
    p = 0.7
    assert outputs(schedule, 3.99) == {"gps": [0, 0], "left": [0, 0], "right": [0, 0]}
    assert outputs(schedule, 4.0)["gps"] == [GpsFault.JUMP, p]       # Lap 5 starts.
    assert outputs(schedule, 5.99)["gps"] == [GpsFault.JUMP, p]
    assert outputs(schedule, 6.0)["gps"] == [0, 0]
    assert outputs(schedule, 9.5) == {"gps": [0, 0], "left": [CameraFault.BARS, p],
                                      "right": [0, 0]}
    assert outputs(schedule, 13.0)["right"] == outputs(schedule, 13.0)["left"] != [0, 0]
    assert outputs(schedule, 16.9) == {"gps": [0, 0], "left": [0, 0], "right": [0, 0]}
    assert [(a, b) for a, b, _ in load_scenario("paper").lap_blocks()] == [
        (1, 4), (5, 6), (7, 8), (9, 10), (11, 12), (13, 14), (15, 17)]


def test_windows_in_seconds_use_time():
    schedule = FaultSchedule(Scenario("t", 3, [FaultWindow("left", "blackout", 2.0, 3.0,
                                                           "seconds", 0.5)]))
    assert outputs(schedule, 0.0, time_s=1.99)["left"] == [0, 0]
    assert outputs(schedule, 0.0, time_s=2.5)["left"] == [CameraFault.BLACKOUT, 0.5]


def test_yaml_scenario_round_trip(tmp_path):
    path = tmp_path / "mine.yaml"
    path.write_text("name: mine\nlaps: 6\nwindows:\n"
                    "  - {sensor: right, fault: bars, start: 2, end: 4, probability: 0.9}\n")
    scenario = load_scenario(str(path))
    assert scenario.windows[0].code() == CameraFault.BARS and scenario.laps == 6


@pytest.mark.parametrize("text, match", [
    ("name: x\nwindowz: []\n", "windowz"),
    ("name: x\nwindows:\n  - {sensor: lidar, fault: bars, start: 0, end: 1}\n", "lidar"),
    ("name: x\nwindows:\n  - {sensor: gps, fault: bars, start: 0, end: 1}\n", "bars"),
    ("name: x\nwindows:\n  - {sensor: gps, fault: jump, start: 2, end: 1}\n", "end"),
    ("name: x\nwindows: [\n", "invalid"),
])
def test_bad_scenario_files_name_the_problem(tmp_path, text, match):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ScenarioError, match=match):
        load_scenario(str(path))


def test_unknown_scenario_lists_the_known_ones():
    with pytest.raises(ScenarioError, match="paper"):
        load_scenario("no_such_scenario")
    assert set(BUILTIN_SCENARIOS) >= {"clean", "paper", "gps_after_4"}
    np.testing.assert_array_equal(load_scenario("clean").windows, [])


def test_every_fault_is_selectable_by_name_and_listed_when_wrong(tmp_path):
    gps = ["jump", "freeze", "dropout", "drift", "noise"]
    camera = ["bars", "blackout", "frozen", "blur", "overexposure", "noise"]
    names = {"gps": gps, "left": camera}
    path = tmp_path / "all.yaml"
    path.write_text("name: all\nwindows:\n" + "".join(
        f"  - {{sensor: {sensor}, fault: {name}, start: {i}, end: {i + 1}}}\n"
        for sensor, faults in names.items() for i, name in enumerate(faults)))
    windows = load_scenario(str(path)).windows
    assert [fault_name(w.sensor, w.code()) for w in windows] == gps + camera
    for sensor, faults in names.items():
        path.write_text(f"name: x\nwindows:\n  - {{sensor: {sensor}, fault: smoke, "
                        "start: 0, end: 1}\n")
        with pytest.raises(ScenarioError, match=re.escape(str(faults))):
            load_scenario(str(path))


def test_a_stretch_scenario_is_named_by_its_faults():
    scenario = load_scenario("stretch:gps=freeze,left=bars@0.7")
    assert scenario.name == "stretch_gps-freeze_left-bars_p0.7" and scenario.laps == 3
    assert [(w.sensor, w.fault, w.start, w.end, w.unit, w.probability)
            for w in scenario.windows] == [("gps", "freeze", 15.0, 25.0, "seconds", 0.7),
                                           ("left", "bars", 15.0, 25.0, "seconds", 0.7)]
    assert load_scenario("stretch:right=blur").windows[0].probability == 1.0
    early = load_scenario("stretch:gps=jump,left=bars@0.7/0-10")  # From the start.
    assert early.name == "stretch_gps-jump_left-bars_p0.7_t0-10"
    assert {(w.start, w.end, w.probability) for w in early.windows} == {(0.0, 10.0, 0.7)}
    assert load_scenario("stretch:gps=jump/30-32.5").windows[0].end == 32.5
    for bad, match in [("stretch:gps", "stretch:<sensor>"), ("stretch:gps=smoke", "smoke"),
                       ("stretch:gps=jump@often", "stretch:<sensor>"),
                       ("stretch:gps=jump/10", "stretch:<sensor>"),
                       ("stretch:gps=jump/10-5", "end"),
                       ("stretch:lidar=jump", "sensor must be")]:
        with pytest.raises(ScenarioError, match=match):
            load_scenario(bad)
