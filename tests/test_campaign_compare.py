"""campaign_compare on hand-made drive results: the criteria lost and gained, and the drives
that differ, with the new campaign's grids prefixed."""

from ebnn_drake.campaign_compare import compare
from ebnn_drake.files import write_json


def result(scenario, fail_safe_ticks=0, crashed=False):
    return {"scenario": scenario, "crashed": crashed, "laps_completed": 3, "laps_target": 3,
            "ticks": 1000, "fail_safe_ticks": fail_safe_ticks, "stopped_safely": False,
            "stop_after_onset_s": None, "rms_lateral_error_m": 0.03}


def campaign(tmp_path, name, grid, fail_safe_ticks):
    """One grid of a clean-GPS drive with the cameras faulted, with ``fail_safe_ticks``."""
    key = f"drives/{grid}/shipped/drive_s0"
    (tmp_path / name / key).mkdir(parents=True, exist_ok=True)
    write_json(tmp_path / name / key / "summary.json", {"max_abs_lateral_error_m": 0.4})
    done = {key: result("stretch:left=bars,right=bars@1", fail_safe_ticks)}
    return [{"grid": grid, "scenario": "stretch:left=bars,right=bars@1",
             "selector": "min_variance", "controller": "ensemble", "done": done,
             "detection": []}], tmp_path / name


def test_a_criterion_that_held_and_breaks_is_lost_and_the_drive_is_named(tmp_path):
    base = campaign(tmp_path, "base", "constant", fail_safe_ticks=10)
    worse = compare(base, campaign(tmp_path, "new", "grip_constant", 30), prefix="grip_")
    criterion = "a clean sensor at every time: fail-safe ≤ 2% of the ticks and every lap"
    assert worse["grids"] == ["constant"] and worse["lost"] == [criterion]
    assert worse["drives"][criterion]["new"]["value"].startswith("fail-safe at most 3.0%")
    assert worse["drive_pairs"] == 1 and worse["drives_that_differ"] == [{
        "drive": "constant/shipped/drive_s0",
        "base": {"crashed": False, "laps": 3, "fail_safe_pct": 1.0, "grip_braked_pct": 0.0,
                 "max_abs_lateral_error_m": 0.4},
        "new": {"crashed": False, "laps": 3, "fail_safe_pct": 3.0, "grip_braked_pct": 0.0,
                "max_abs_lateral_error_m": 0.4}}]
    better = compare(campaign(tmp_path, "new", "constant", 30), base)
    assert better["gained"] == [criterion] and better["lost"] == []
    same = compare(base, base)
    assert (same["lost"], same["gained"], same["drives_that_differ"]) == ([], [], [])
    recorded = campaign(tmp_path, "new", "constant", 10)  # Since grip_braked_ticks exists.
    next(iter(recorded[0][0]["done"].values()))["grip_braked_ticks"] = 0
    assert compare(base, recorded)["drives_that_differ"] == []
    assert compare(base, campaign(tmp_path, "new", "other", 30))["drive_pairs"] == 0
    one = campaign(tmp_path, "one", "stop_constant", 10)
    one = (one[0] + campaign(tmp_path, "one", "constant", 30)[0], one[1])  # Two grids.
    assert compare(one, one, base_prefix="stop_")["lost"] == [criterion]


def test_a_condition_driven_on_one_side_only_is_not_compared(tmp_path):
    base = campaign(tmp_path, "base", "constant", fail_safe_ticks=10)
    key = "drives/constant/shipped/drive_s1"
    (tmp_path / "base" / key).mkdir(parents=True)
    crash = dict(result("stretch:gps=jump@1"), crashed=True, laps_completed=1)
    base[0].append({"grid": "constant", "scenario": "stretch:gps=jump@1", "selector": "min_variance",
                    "controller": "ensemble", "done": {key: crash}, "detection": []})
    screen = compare(base, campaign(tmp_path, "new", "constant", fail_safe_ticks=10))
    assert screen["drives"]["no drive leaves the track"]["base"]["value"] == "0 of 1 crashed"
    assert screen["not_compared"] == {"base": ["constant ensemble stretch:gps=jump@1"], "new": []}
    assert (screen["lost"], screen["gained"], screen["unpaired_drives"]) == (
        [], [], {"base": 0, "new": 0})
    assert compare(base, base)["drives"]["no drive leaves the track"]["base"]["pass"] is False
