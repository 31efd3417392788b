import numpy as np
import pytest

from ebnn_drake.config import TICK_S, GpsConfig, MonitorConfig
from ebnn_drake.monitor_replay import GENTLE_TURN, model_car, replay
from ebnn_drake.systems.gps_innovation_monitor import (
    ROW,
    GpsInnovationMonitor,
    innovations_m,
    window_ramps_m,
    window_shifts_m,
)

CONTROL = GENTLE_TURN


def fixes(n, speed=5.0, control=CONTROL):
    """The noise-free fixes of the model car driving under ``control`` for n ticks."""
    return list(model_car(n, speed, control))


def shifted(fix, dy):
    return fix + np.r_[0.0, dy, np.zeros(5)]


def noisy_drift(seed, probability, ticks=140):
    """(the model car's fixes with the default GPS noise, the bias (m) of a 0.2 m/s drift
    from tick 40 on, present on each tick with ``probability``)."""
    rng = np.random.default_rng(seed)
    noise = np.c_[0.005 * rng.standard_normal((ticks, 2)), 0.001 * rng.standard_normal(ticks),
                  np.zeros(ticks), 0.01 * rng.standard_normal((ticks, 2)),
                  0.005 * rng.standard_normal(ticks)]
    bias = np.r_[np.zeros(40), 0.01 * np.arange(ticks - 40) * (rng.random(ticks - 40) < probability)]
    return [f + n for f, n in zip(fixes(ticks), noise)], bias


def suspects(readings, window_s=0.2, control=CONTROL, **config):
    """The monitor's flags under a constant ``control`` (by default a returning stream is
    passed at its third fix)."""
    readings = np.array(readings)
    return list(replay(readings, np.tile(control, (len(readings), 1)), gps_window_s=window_s,
                       **config))


def test_fixes_that_follow_from_each_other_are_not_suspect_even_in_a_turn():
    assert suspects(fixes(60), window_s=2.0) == [0.0] * 60
    # A circle of radius 6 m at 5 m/s: dead reckoning by the trapezoid rule over 2 s of fixes
    # stays within millimetres of the arc.
    omega, r = 5.0 / 6.0, 6.0
    arc = [np.array([r * np.sin(omega * t), r * (1 - np.cos(omega * t)), omega * t, 0.0, 5.0,
                     0.0, omega]) for t in TICK_S * np.arange(41)]
    history = np.full((40, ROW), np.nan)
    for f in arc[:-1]:
        _, entry = innovations_m(f, history)
        history = np.vstack([history[1:], np.r_[f, entry, entry, 0.0, 1.0, 1.0]])
    distances, _ = innovations_m(arc[-1], history)
    assert len(distances) == 40 and distances.max() < 0.01


def test_a_stale_a_lost_or_a_jumped_fix_is_suspect_and_the_stream_is_trusted_once_it_returns():
    clean = fixes(10)
    # The repeated fix did not move 25 cm. A stale fix places nothing and the window starts
    # over from it, as from a lost fix: the first fresh one is judged by its velocity against
    # the car's motion from the last passed fix, agrees, and is passed at once.
    stale = clean[:2] + [clean[1]] * 3 + clean[5:]
    assert suspects(stale) == [0.0, 0.0, 1.0, 1.0, 1.0] + [0.0] * 5
    lost = clean[:2] + [np.full(7, np.nan)] + clean[3:6]
    assert suspects(lost) == [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    jumped = clean[:2] + [shifted(f, 3.0) for f in clean[2:5]] + clean[5:]
    assert suspects(jumped) == [0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0] + [0.0] * 3  # The third.
    # Returning with a heading 0.1 rad off the car's motion is no return (and such fixes do
    # not move as their heading says: 2.5 cm a tick, so the window holds them too).
    turned = jumped[:5] + [f + np.r_[0.0, 0.0, 0.1, np.zeros(4)] for f in clean[5:]]
    assert suspects(turned) == [0.0, 0.0] + [1.0] * 8


def test_a_repeated_fix_is_suspect_however_slowly_the_car_moves_unless_the_gps_has_no_noise():
    """A slow car's stale fix moves less than the limit and keeps nearly its velocity: only
    the repeat tells (at 0.3 m/s its offset grows 1.5 cm a tick, under every limit for two
    ticks). A repeat never counts towards a return, and a fresh fix after it that follows
    from the motion is passed at once."""
    slow = fixes(6, speed=0.3)
    stale = slow[:2] + [slow[1]] * 2 + slow[4:]
    assert suspects(stale, gps_flag_repeated_fix=False) == [0.0] * 6
    assert suspects(stale) == [0.0, 0.0, 1.0, 1.0, 0.0, 0.0]
    standing = [fixes(1, speed=0.0)[0]] * 5  # Exactly what a noise-free GPS gives a standing car.
    assert suspects(standing, control=np.zeros(2)) == [0.0] + [1.0] * 4
    noiseless = GpsConfig(position_noise_m=0.0, yaw_noise_rad=0.0, velocity_noise_mps=0.0,
                          yaw_rate_noise_radps=0.0)
    assert not replay(np.array(standing), np.zeros((5, 2)), gps_config=noiseless).any()


def test_between_stale_fixes_each_fresh_one_is_passed():
    """An intermittent freeze of a car speeding up (0.1 to 3.5 m/s): each stale fix is suspect
    and each fresh one between them is passed. A stale fix places nothing, so neither it nor
    the fixes dead-reckoned across it on its stale velocity judge the next one (before, all of
    them were suspect until the stale ones had left the window)."""
    launch = np.array([0.0, 0.4])
    rng = np.random.default_rng(0)
    noisy = [f + np.r_[rng.normal(0.0, 0.005, 2), np.zeros(5)] for f in fixes(80, 0.1, launch)]
    readings = noisy[:10] + [noisy[k - k % 3] for k in range(10, 60)] + noisy[60:]
    flags = suspects(readings, window_s=2.0, control=launch)
    assert [k for k, f in enumerate(flags) if f] == [k for k in range(10, 60) if k % 3]


def test_the_limits_grow_with_a_noisier_gps_and_still_see_a_jump():
    noisy = GpsConfig(position_noise_m=0.02, yaw_noise_rad=0.004, velocity_noise_mps=0.04,
                      yaw_rate_noise_radps=0.02)  # 4x the default's noise.
    std = np.array([0.02, 0.02, 0.004, 0.0, 0.04, 0.04, 0.02])
    stream = np.array(fixes(200)) + std * np.random.default_rng(0).standard_normal((200, 7))
    stream[150] = shifted(stream[150], 0.5)
    controls = np.tile(CONTROL, (200, 1))
    flags = replay(stream, controls, gps_config=noisy)
    assert np.flatnonzero(flags).tolist() == [150, 151, 152]  # Passed at the third fresh fix.
    # Judged by the default GPS's limits, the same clean fixes are suspect again and again.
    assert replay(stream, controls)[:150].sum() > 10


def test_a_stream_that_returns_for_single_fixes_stays_suspect():
    """Clean fixes between jumped ones (an intermittent fault) each return alone: fewer in a
    row than gps_reacquire_ticks, so the window decides."""
    clean = fixes(12)
    flickering = clean[:2] + [shifted(f, 3.0) if k % 2 else f
                              for k, f in enumerate(clean[2:8])] + clean[8:]
    assert suspects(flickering) == [0.0, 0.0, 0.0] + [1.0] * 7 + [0.0] * 2


def test_a_stale_fix_of_a_car_speeding_up_from_rest_is_suspect_by_its_velocity():
    """Full throttle from rest: the car moves 5 mm in the first tick and 4 cm in three, under
    the 6 cm limit, so a stale fix passes the window; its velocity stays 0 where the car
    under the applied throttle reaches 0.19 m/s in a tick."""
    launch = np.array([0.0, 1.0])
    clean = fixes(9, speed=0.0, control=launch)
    stale = clean[:2] + [clean[1]] * 4 + clean[6:]
    assert suspects(stale, control=launch, gps_max_velocity_innovation_mps=0.0,
                    gps_flag_repeated_fix=False)[:5] == [0.0] * 5
    flags = suspects(stale, control=launch, gps_flag_repeated_fix=False)
    assert flags[:2] == [0.0, 0.0] and all(flags[2:6]) and flags[8:] == [0.0]
    assert not any(suspects(clean, control=launch))


def test_a_slow_drift_is_suspect_once_it_has_grown_by_the_limit_and_while_it_grows():
    """A 0.2 m/s drift (1 cm per tick) under the 6 cm limit: each step is ordinary, but over
    the 2 s window the fixes part from dead reckoning after 7 ticks, the newest fixes' mean
    from the older ones' by the 4.5 cm shift limit after 5, the newest fix alone from the
    others' mean by its 3 cm limit after 4, and the ramp over the newest fixes sums to its 3
    cm after 3 (the bias 2 cm); it stays suspect while it grows (a smooth stream never
    returns), and once the drift is gone the fixes agree with the car's motion from the last
    passed fix: passed at the third."""
    clean = fixes(100)
    drifting = [shifted(f, 0.01 * min(max(0, k - 5), 80)) for k, f in enumerate(clean)]
    drifting[86:] = clean[86:]
    flags = suspects(drifting, window_s=2.0)
    assert flags[:8] == [0.0] * 8 and all(flags[8:88]) and flags[88:] == [0.0] * 12
    off = {"gps_max_ramp_m": 0.0}
    assert suspects(drifting, window_s=2.0, **off).index(1.0) == 9
    assert suspects(drifting, window_s=2.0, gps_max_newest_shift_m=0.0, **off).index(1.0) == 10
    assert suspects(drifting, window_s=2.0, gps_max_newest_shift_m=0.0, gps_max_shift_m=0.0,
                    **off).index(1.0) == 12
    # The one-tick check alone (a window of one tick) never sees it.
    assert not any(suspects(drifting[:40], window_s=TICK_S))


def test_an_intermittent_drift_does_not_return_to_a_state_anchored_on_its_own_bias():
    """The same drift present on 70 % of the ticks, noisy fixes: between the clean fixes a
    biased run breaks off and agrees with the state carried from the last passed fix, which,
    passed while the bias was inside the limits, carries some of it. Judged by the carried
    state alone such returns ratchet the anchor along the drift (fixes 10-57 cm off passed in
    one of these streams); judged also against the passed fixes of the window, none beyond
    the 6 cm limit is passed, and the clean fixes are passed as often. (Without the newest
    fix's own shift limit and the ramp, which flag most of those fixes before any return:
    test_a_sparse_drift_is_seen_in_the_newest_fix_alone; and with returns of two fixes, the
    default before docs/results/gps_reacquire: of three, no biased run here is long enough;
    and without gps_return_nearer, which alone passes none of these returns either.)"""
    passed_biased = {}
    for seed in range(4):
        noisy, bias = noisy_drift(seed, 0.7)
        readings = [shifted(f, b) for f, b in zip(noisy, bias)]
        for rule in (False, True):
            flags = np.array(suspects(readings, window_s=2.0, gps_return_checks_window=rule,
                                      gps_max_newest_shift_m=0.0, gps_max_ramp_m=0.0,
                                      gps_reacquire_ticks=2, gps_return_nearer=False))
            found = passed_biased.setdefault(rule, [0, 0])
            found[0] += int(((flags == 0) & (bias > 0.06)).sum())
            found[1] += int(((flags == 0) & (bias == 0))[40:].sum())
    assert passed_biased[False][0] > 10 and passed_biased[True][0] == 0
    assert passed_biased[True][1] >= passed_biased[False][1]


def test_a_slow_drift_on_most_ticks_does_not_return_away_from_the_carried_state():
    """A 0.035 m/s drift on 80 % of the ticks, noisy fixes, for 10 s: once the passed fixes
    have left the window, a biased run that breaks off from a clean fix agrees with the state
    carried from the last passed one within its allowance, which grows 2 cm/s while the bias
    grows 3.5, and would be passed as a return, anchoring the carried state on the drift
    (hundreds of fixes 6-30 cm off passed). Its first fix is farther from the carried state
    than the clean fix it broke off from: a stream coming back to the car's motion comes
    nearer. With that rule none beyond 6 cm is passed."""
    passed = {False: 0, True: 0}
    for seed in range(1, 4):
        noisy, bias = noisy_drift(seed, 0.8, ticks=240)
        readings = [shifted(f, b * 0.035 / 0.2) for f, b in zip(noisy, bias)]
        for rule in passed:
            flags = np.array(suspects(readings, window_s=2.0, gps_return_nearer=rule))
            passed[rule] += int(((flags == 0) & (bias * 0.035 / 0.2 > 0.06)).sum())
    assert passed[False] > 100 and passed[True] == 0


def test_a_return_after_noisy_fixes_is_judged_through_them_with_the_cars_motion():
    """Large noise on 70 % of the ticks for 2 s corrupts the fixes' yaws too: reckoned through
    their own headings the window's passed fixes would disagree with every clean fix that
    returns between them. Reckoned with the carried state's velocity the return is judged as
    without the check: the same flags, tick for tick, and no noisy fix passed."""
    clean = fixes(120)
    for seed in range(4):
        rng = np.random.default_rng(seed)
        present = np.r_[np.zeros(40), rng.random(40) < 0.7, np.zeros(40)].astype(bool)
        readings = [f + np.r_[0.005 * rng.standard_normal(2), 0.001 * rng.standard_normal(), 0.0,
                              0.01 * rng.standard_normal(2), 0.0]
                    + p * np.r_[rng.standard_normal(2), 0.3 * rng.standard_normal(), np.zeros(4)]
                    for f, p in zip(clean, present)]
        flags = np.array(suspects(readings, window_s=2.0))
        assert np.array_equal(flags, suspects(readings, window_s=2.0,
                                              gps_return_checks_window=False))
        assert flags[present].all() and not flags[82:].any()


def test_the_window_alone_holds_a_returned_stream_and_passes_a_stream_shifted_for_good():
    """gps_reacquire_ticks 0: after a jump the stream stays suspect until the jumped fixes
    have left the window (a stale fix never stays in it: the window starts over from one).
    Either way a stream shifted for good moves as a car does, so it is passed once the window
    holds none of the fixes before (the monitor judges how a stream moves, not where it is)."""
    assert MonitorConfig().gps_reacquire_ticks == 3
    assert MonitorConfig().gps_max_velocity_innovation_mps == 0.1
    clean = fixes(10)
    back = clean[:2] + [shifted(f, 3.0) for f in clean[2:5]] + clean[5:]
    assert suspects(back, gps_reacquire_ticks=0) == [0.0, 0.0] + [1.0] * 7 + [0.0]
    stale = clean[:2] + [clean[1]] * 3 + clean[5:]
    assert suspects(stale, gps_reacquire_ticks=0) == [0.0, 0.0, 1.0, 1.0, 1.0] + [0.0] * 5
    jumped = clean[:2] + [shifted(f, 3.0) for f in clean[2:]]
    assert suspects(jumped) == [0.0, 0.0] + [1.0] * 4 + [0.0] * 4


def test_the_speed_and_estimate_are_the_last_passed_fix_carried_through_the_controls():
    monitor = GpsInnovationMonitor(MonitorConfig(enabled=True))
    context = monitor.CreateDefaultContext()
    assert np.isnan(monitor.GetOutputPort("speed").Eval(context)[0])  # No fix yet.
    assert np.isnan(monitor.GetOutputPort("estimate").Eval(context)).all()
    braking = np.array([0.0, -1.0])
    monitor.GetInputPort("control").FixValue(context, braking)
    clean = fixes(2)
    for k, reading in enumerate(clean + [np.full(7, np.nan)] * 20):
        context.SetTime(k * TICK_S)
        monitor.GetInputPort("control").FixValue(context, CONTROL if k < 2 else braking)
        monitor.GetInputPort("gps").FixValue(context, reading)
        context.SetDiscreteState(monitor.EvalUniquePeriodicDiscreteUpdate(context).value())
        if k == 0:  # The first fix passes unjudged: it places nothing yet.
            assert monitor.GetOutputPort("speed").Eval(context)[0] == 5.0
            assert np.isnan(monitor.GetOutputPort("estimate").Eval(context)).all()
        if k == 1:
            np.testing.assert_array_equal(monitor.GetOutputPort("estimate").Eval(context),
                                          clean[1])
    # One second of full braking from 5 m/s without a fix: the model has the car standing.
    assert monitor.GetOutputPort("speed").Eval(context)[0] < 0.5
    estimate = monitor.GetOutputPort("estimate").Eval(context)
    assert np.hypot(*estimate[4:6]) < 0.5 and 1.0 < estimate[0] < 5.0  # It stopped ahead.


def test_a_fix_whose_yaw_parts_from_the_carried_state_is_suspect_and_does_not_anchor_it():
    """A fix in place but turned 0.1 rad (a noisy fix whose position passed by chance) would
    become the carried state, and its dead reckoning would run off the car at 0.5 m/s."""
    clean = fixes(40)
    readings = clean[:20] + [clean[20] + np.r_[0.0, 0.0, 0.1, np.zeros(4)]] + clean[21:]
    control = np.tile(CONTROL, (40, 1))
    flags, estimate = replay(np.array(readings), control, estimates=True)
    assert flags[20] == 1.0 and not flags[:20].any()
    assert np.abs(estimate[20:, 2] - np.array(clean[20:])[:, 2]).max() < 1e-9
    before, estimate = replay(np.array(readings), control, estimates=True,
                              gps_check_fix_yaw=False)
    assert before[20] == 0.0 and abs(estimate[20, 2] - clean[20][2] - 0.1) < 1e-9
    # A turned first fix passes unjudged and sets the carried state: the fixes after it are
    # suspect by their yaw for gps_velocity_max_s only, then the window passes them.
    first = [clean[0] + np.r_[0.0, 0.0, 0.1, np.zeros(4)]] + clean[1:]
    flags = replay(np.array(first), control, gps_velocity_max_s=0.5)
    assert flags[1] == 1.0 and not flags[12:].any()


def test_a_stream_faulty_from_its_first_fix_places_the_car_only_once_it_is_clean():
    """A jumped first fix passes (nothing to judge it by) but is not an estimate; the
    estimate is the first fix checked against an earlier one, once the stream is clean."""
    clean = fixes(40)
    readings = [shifted(clean[k], 3.0 * (-1) ** k) for k in range(5)] + clean[5:]
    flags, estimate = replay(np.array(readings), np.tile(CONTROL, (40, 1)), estimates=True,
                             gps_window_s=0.2)
    assert flags[0] == 0 and flags[1:5].all()
    assert np.isnan(estimate[:5]).all()
    first = np.flatnonzero(np.isfinite(estimate[:, 0]))[0]
    np.testing.assert_array_equal(estimate[first], clean[first])


def test_monitor_replay_reports_the_flags_a_setting_changes(tmp_path, capsys):
    import json

    from ebnn_drake.monitor_replay import main
    slow = fixes(6, speed=0.3)
    np.savez(tmp_path / "log.npz", gps=np.array(slow[:2] + [slow[1]] * 2 + slow[4:]),
             control=np.tile(CONTROL, (6, 1)))
    main([str(tmp_path / "*.npz"), "gps_flag_repeated_fix=false"])
    report = json.loads(capsys.readouterr().out)
    assert report["settings"] == {"gps_flag_repeated_fix": False}
    assert report["per_drive"][0]["changed_ticks"] == 2
    assert report["per_drive"][0]["replays_log"] is None  # No flags logged.
    log = dict(np.load(tmp_path / "log.npz"))
    flags = np.r_[replay(log["gps"], log["control"])[:-1], np.nan][:, None]
    for name, logged, replays in [("same", flags, True), ("other", 1.0 - flags, False)]:
        np.savez(tmp_path / f"{name}.npz", **log, gps_suspect=logged)
        main([str(tmp_path / f"{name}.npz")])
        assert json.loads(capsys.readouterr().out)["per_drive"][0]["replays_log"] is replays
    with pytest.raises(SystemExit, match="true or false"):
        main([str(tmp_path / "*.npz"), "gps_flag_repeated_fix=no"])


def test_the_estimate_error_is_measured_by_the_time_since_the_last_passed_fix(tmp_path):
    """A turned fix anchors the carried state without the yaw check: its dead reckoning
    parts from the car more the longer no fix passes (here a lost stream)."""
    from ebnn_drake.monitor_replay import estimate_errors
    truth = np.array(fixes(60))
    gps = truth.copy()
    gps[20, 2] += 0.1
    gps[21:] = np.nan
    np.savez(tmp_path / "log.npz", gps=gps, state=truth, control=np.tile(CONTROL, (60, 1)))
    path = [str(tmp_path / "log.npz")]
    with_check = estimate_errors(path)["by_age"]
    without = estimate_errors(path, gps_check_fix_yaw=False)["by_age"]
    assert list(without) == ["0-0.5 s", "0.5-1 s", "1-2 s"]
    assert without["1-2 s"]["max_m"] > 0.5 and with_check["1-2 s"]["max_m"] < 0.01
    assert without["0-0.5 s"]["max_yaw_rad"] > 0.09 and with_check["1-2 s"]["max_yaw_rad"] < 1e-3


def test_the_monitor_on_a_datasets_episodes_counts_its_flags(tmp_path):
    """Each episode is replayed from its start with its executed controls: a noisy clean
    stream is never flagged, a stale stretch in the second episode is."""
    from ebnn_drake.learning.dataset import DatasetWriter, write_shard
    from ebnn_drake.monitor_replay import clean_flags
    rng = np.random.default_rng(0)
    writer = DatasetWriter(tmp_path, {})
    for episode in (0, 1):
        gps = np.array(fixes(30)) + rng.normal(0.0, 0.002, (30, 7))
        if episode:
            gps[10:14] = gps[9]
        n = len(gps)
        arrays = {"time": TICK_S * np.arange(n), "lap": np.zeros(n, int),
                  "episode": np.full(n, episode), "gps": gps.astype(np.float32),
                  "left": np.zeros((n, 2, 2, 3), np.uint8), "right": np.zeros((n, 2, 2, 3), np.uint8),
                  "label": np.tile(CONTROL, (n, 1)), "executed": np.tile(CONTROL, (n, 1)),
                  "state": gps, **{f"{s}_fault_present": np.zeros(n) for s in ("gps", "left", "right")}}
        writer.record(write_shard(tmp_path, episode, arrays))
    result = clean_flags(tmp_path)
    assert (result["episodes"], result["ticks"]) == (2, 60)
    assert list(result["flagged_ticks"]) == [1] and result["flagged_ticks"][1][:4] == [10, 11, 12, 13]


def test_the_window_shifts_are_the_steps_between_the_means_of_the_newest_and_older_fixes():
    assert window_shifts_m(np.zeros((1, 2))).tolist() == [0.0]
    assert np.all(window_shifts_m(np.ones((5, 2))) == 0.0)
    offsets = np.zeros((8, 2))
    offsets[-1] = [0.03, 0.04]  # The newest 5 cm off: the split after it is the largest.
    shifts = window_shifts_m(offsets)
    assert len(shifts) == 7 and shifts[0] == shifts.max() == pytest.approx(0.05 * np.sqrt(7 / 8))
    offsets[-4:] = [0.0, 0.02]  # The newest 4 stepped by 2 cm: 2 cm * sqrt(4 * 4 / 8).
    shifts = window_shifts_m(offsets)
    assert shifts.max() == shifts[3] == pytest.approx(0.02 * np.sqrt(2))
    assert shifts[0] == pytest.approx(0.02 * 4 / 7 * np.sqrt(7 / 8))  # The newest alone.


def test_a_sparse_drift_is_seen_in_the_newest_fix_alone():
    """A 0.2 m/s drift on 30 % of the ticks, noisy fixes: each biased fix sits among clean
    ones, so the mean of the newest fixes hardly moves and the largest shift (4.5 cm) misses
    the biased fix until its bias is about 5 cm; the newest fix alone against the others'
    mean, at its own 3 cm limit (its clean spread is the smallest), passes at most one of
    them, none beyond 3 cm (the ramp, whose n = 1 is that split, off). The clean streams are
    flagged nowhere either way."""
    passed = {0.0: [], 0.03: []}
    for seed in range(12):
        noisy, bias = noisy_drift(seed, 0.3)
        assert not any(suspects(noisy, window_s=2.0))
        readings = [shifted(f, b) for f, b in zip(noisy, bias)]
        for limit, found in passed.items():
            flags = np.array(suspects(readings, window_s=2.0, gps_max_newest_shift_m=limit,
                                      gps_max_ramp_m=0.0))
            found += bias[(flags == 0) & (bias > 0.02)].tolist()  # Material: > 4 noise stds.
    assert len(passed[0.0]) >= 5 and max(passed[0.0]) > 0.04
    assert len(passed[0.03]) <= 1 and max(passed[0.03], default=0.0) <= 0.03 + 1e-9


def test_the_window_ramps_weigh_each_fix_by_the_bias_a_drift_would_carry():
    assert window_ramps_m(np.zeros((1, 2)), 10, 0.1).tolist() == [0.0]
    assert np.allclose(window_ramps_m(np.ones((8, 2)), 10, 0.1), 0.0)
    offsets = np.zeros((8, 2))
    offsets[-4:, 1] = 0.01 * np.arange(1, 5)  # 1 cm a fix over the newest 4.
    ramps = window_ramps_m(offsets, 10, 0.0)
    ramp = np.r_[np.zeros(4), np.arange(1, 5)]
    assert len(ramps) == 7 and ramps.max() == ramps[3] == pytest.approx(
        0.01 * np.linalg.norm(ramp - ramp.mean()))
    assert ramps[0] == pytest.approx(window_shifts_m(offsets)[0])  # The newest fix alone.
    assert len(window_ramps_m(offsets, 3, 0.0)) == 3  # Up to the newest 3 only.
    assert np.all(window_ramps_m(offsets, 10, 0.1) < ramps)  # The walk's spread divides them.
    # Each n has the spread of one fix's white noise, with a random walk of `walk` times it
    # per fix added too: the ramps are divided by the walk's share.
    rng = np.random.default_rng(0)
    white = rng.standard_normal((4000, 40, 2))
    walked = white + 0.3 * np.cumsum(rng.standard_normal((4000, 40, 2)), axis=1)
    for draws, walk in ((white, 0.0), (walked, 0.3)):
        spread = np.sqrt(np.mean([window_ramps_m(o, 39, walk) ** 2 for o in draws], axis=0) / 2)
        assert np.all(np.abs(spread - 1.0) < 0.06)
    assert np.sqrt(np.mean([window_ramps_m(o, 39, 0.0)[-1] ** 2 for o in walked]) / 2) > 3.0


def test_a_slow_drift_is_seen_sooner_by_the_ramp_and_a_clean_stream_nowhere():
    """A 0.07 m/s drift (3.5 mm a tick, 0.7 noise stds) on noisy fixes: it is material (2 cm)
    from its sixth tick, and a single fix parts from the others by the 3 cm limit some ticks
    later; the ramp sums the window's evidence as the bias grows and passes about half as many
    material fixes (26 and 14 here). The clean streams are flagged nowhere either way."""
    default = MonitorConfig().gps_max_ramp_m
    passed = {0.0: 0, default: 0}
    for seed in range(12):
        noisy, bias = noisy_drift(seed, 1.0, ticks=100)
        assert not any(suspects(noisy, window_s=2.0))
        readings = [shifted(f, b * 0.07 / 0.2) for f, b in zip(noisy, bias)]
        for limit in passed:
            flags = np.array(suspects(readings, window_s=2.0, gps_max_ramp_m=limit))
            passed[limit] += int(((flags == 0) & (bias * 0.07 / 0.2 > 0.02)).sum())
    assert passed[0.0] >= 24 and passed[default] <= 0.6 * passed[0.0]


def test_the_noise_sweep_counts_the_missed_fixes_and_the_flags_after_the_fault():
    """Strong noise: every material fix flagged either way; after it the window alone holds
    the clean fixes for its 2 s (40 of the 100 ticks after), the return rule for a tick."""
    from ebnn_drake.monitor_replay import noise_sweep
    result = noise_sweep(seeds=1, stds_m=(1.0,), gps_reacquire_ticks=0)[1.0]
    assert result["default"]["missed_pct"] == result["settings"]["missed_pct"] == 0.0
    assert result["default"]["after_pct"] <= 2.0
    assert result["settings"]["after_pct"] == 40.0
