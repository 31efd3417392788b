"""Issue #9's survival criteria on hand-made drive results: each criterion holds or breaks
where it should."""

from ebnn_drake.survival_criteria import survival_criteria


def result(scenario, crashed=False, laps=3, stopped=None, fail_safe_ticks=0):
    return {"scenario": scenario, "crashed": crashed, "laps_completed": laps, "laps_target": 3,
            "ticks": 1000, "fail_safe_ticks": fail_safe_ticks,
            "stopped_safely": stopped is not None, "stop_after_onset_s": stopped}


def condition(name, results, detection=()):
    done = {f"drives/{name}/set/drive_s{i}": r for i, r in enumerate(results)}
    return {"grid": name, "scenario": name, "selector": "min_variance",
            "controller": "ensemble", "done": done, "detection": list(detection)}


def auroc(value):
    return {"mean": value, "low": value, "high": value}


def test_each_criterion_holds_or_breaks_on_the_drives_that_decide_it():
    three = "stretch:gps=jump,left=bars,right=bars"
    conditions = [
        condition("clean", [result("clean"), result("clean", fail_safe_ticks=3)]),
        condition("one", [result("stretch:gps=jump@1", fail_safe_ticks=10)],
                  [{"learner": "gps", "fault": "jump", "auroc": {
                      "variance": auroc(0.95), "selector": auroc(0.999)},
                    "latency_ticks": auroc(1.0), "time_on_corrupted_pct": auroc(0.5),
                    "selector_errors": {
                        "missed_pct": auroc(0.0), "false_alarm_pct": auroc(0.2),
                        "false_alarm_standing_pct": auroc(0.05),
                        "false_alarm_after_window_pct": auroc(0.15)}}]),
        condition("pair", [result("stretch:left=bars,right=bars@1", crashed=True,
                                            laps=1)],
                  [{"learner": "left", "fault": "bars", "auroc": {"variance": auroc(0.999)},
                    "latency_ticks": auroc(5.0), "time_on_corrupted_pct": auroc(0.0)}]),
        condition("all", [result(f"{three}@1", stopped=1.5),
                                    result(f"{three}@1", stopped=3.5)]),
        condition("some", [result(f"{three}@0.7", stopped=2.0),
                                     result(f"{three}@0.7"), result(f"{three}@0.7", laps=2)]),
        # All three sensors faulted, one block after another: a clean sensor at every time.
        condition("paper", [result("paper", laps=3)]),
    ]
    criteria = survival_criteria(conditions)
    rows = {r["criterion"].split(":")[0]: r for r in criteria["drives"]}
    assert not rows["no drive leaves the track"]["pass"]
    assert rows["no drive leaves the track"]["value"] == "1 of 10 crashed"
    stop = rows["all three faulted at once, p = 1"]
    assert (stop["drives"], stop["pass"]) == (2, False) and "3.50 s" in stop["broken"][0]
    some = rows["all three faulted at once, p < 1"]
    assert (some["drives"], len(some["broken"])) == (3, 1)  # Neither stopped nor 3 laps.
    clean = rows["no clean drive engages the fail-safe"]
    assert (clean["drives"], clean["pass"]) == (2, False)
    left = rows["a clean sensor at every time"]
    assert left["drives"] == 3 and len(left["broken"]) == 1  # The crash; 1% fail-safe is fine.
    gps, cam = criteria["detection"]
    assert (gps["learner"], gps["score"], gps["pass"], gps["variance_pass"]) == (
        "gps", "selector", True, False)
    assert (cam["learner"], cam["score"], cam["pass"], cam["variance_pass"]) == (
        "left", "variance", False, True)  # Its latency breaks it.
    assert cam["latency_ticks"] == (5.0, "pair: pair (min_variance)")
    assert gps["false_alarm_pct"] == (0.2, "one: one (min_variance)")
    assert gps["false_alarm_parts"] == {"false_alarm_standing_pct": 0.05,
                                        "false_alarm_after_window_pct": 0.15}
    assert "false_alarm_pct" not in cam  # Its drives logged no selector score.


def test_no_criteria_without_faulted_ensemble_drives():
    assert survival_criteria([condition("clean", [result("clean")])]) is None


def test_the_slowest_stop_is_the_longest_time_and_a_missing_stop_is_slower():
    three = "stretch:gps=jump,left=bars,right=bars@1"
    stop = lambda *stops: survival_criteria([condition("all", [
        result(three, stopped=s) for s in stops])])["drives"][1]["value"]
    assert stop(9.0, 12.0).endswith("slowest 12.00 s")
    assert stop(9.0, None).endswith("slowest no stop")


def test_the_grip_checks_brake_is_said_beside_the_fail_safe_not_counted_in_it():
    one = lambda braked: dict(result("stretch:gps=jump@1", fail_safe_ticks=10),
                              grip_braked_ticks=braked)
    row = lambda *braked: survival_criteria([condition("one", [one(b) for b in braked])])[
        "drives"][-1]
    assert row(0, 0)["value"] == "fail-safe at most 1.0%, 2 of 2 completed"
    braked = row(0, 35)
    assert braked["pass"] and braked["value"].endswith(
        "; the grip check braked 1 of them, at most 3.5% of the ticks")
