import numpy as np
import pytest

from ebnn_drake.config import TICK_S, MonitorConfig, TrackConfig, VehicleConfig
from ebnn_drake.dynamics import vehicle_params, vehicle_step
from ebnn_drake.systems.fail_safe_steering import FailSafeSteering
from ebnn_drake.systems.track_departure_monitor import TrackDepartureMonitor
from ebnn_drake.track import OvalTrack

TURN_ENTRY = 7.5  # Arc length (m) where the default oval's first turn (radius 6 m) begins.


def departing(state, fraction=0.4, horizon_s=0.5, grip_fraction=0.8, port="departing",
              **config):
    """The monitor's flag for a car in ``state`` on the default oval (half width 1.5 m)."""
    monitor = TrackDepartureMonitor(OvalTrack(TrackConfig()), MonitorConfig(
        departure_fraction=fraction, departure_horizon_s=horizon_s,
        departure_grip_fraction=grip_fraction, **config))
    context = monitor.CreateDefaultContext()
    monitor.GetInputPort("estimate").FixValue(context, np.asarray(state, dtype=float))
    return monitor.GetOutputPort(port).Eval(context)[0]


def car(lateral, heading=0.0, speed=5.0, side_slip_mps=0.0):
    """A state on the bottom straight (y = -R, driving +x), ``lateral`` m left of the line."""
    return [0.0, -6.0 + lateral, heading, 0.0, speed, side_slip_mps, 0.0]


@pytest.mark.parametrize("state, expected", [
    (car(0.0), 0.0),                          # On the line, along it.
    (car(0.5), 0.0),                          # Half a metre off, parallel: 0.5 < 0.6 m.
    (car(0.5, heading=0.1), 1.0),             # Heading out at 0.5 m/s: 0.75 m in 0.5 s.
    (car(0.7, heading=-0.3), 0.0),            # Beyond the limit but turning back.
    (car(-0.5, heading=-0.1), 1.0),           # Either side.
    (car(0.3, side_slip_mps=1.0), 1.0),       # Sliding out sideways: 0.8 m in 0.5 s.
    (car(0.7, speed=0.0), 0.0),               # Standing beyond the limit: whoever drives
    (car(0.7), 0.0),                          # it on is judged by where it heads: along,
    (car(0.7, heading=0.05), 1.0),            # or further out (0.25 m/s);
    (car(0.7, speed=0.0, side_slip_mps=0.05), 0.0),  # a standing car's velocity noise.
    (np.full(7, np.nan), 0.0),                # No estimate yet: no judgement.
])
def test_it_flags_a_car_whose_predicted_pose_leaves_the_inner_band(state, expected):
    assert departing(state) == expected


def test_the_rule_before_held_a_car_standing_beyond_the_band():
    monitor = TrackDepartureMonitor(OvalTrack(TrackConfig()),
                                    MonitorConfig(departure_needs_outward=False))
    context = monitor.CreateDefaultContext()
    for state, expected in ((car(0.7, speed=0.0), 1.0), (car(0.7), 1.0), (car(0.5), 0.0)):
        monitor.GetInputPort("estimate").FixValue(context, np.asarray(state, dtype=float))
        assert monitor.GetOutputPort("departing").Eval(context)[0] == expected


def test_the_band_scales_with_the_track_and_the_horizon():
    assert departing(car(0.5, heading=0.1), fraction=0.6) == 0.0  # Limit 0.9 m.
    assert departing(car(0.5, heading=0.1), horizon_s=0.1) == 0.0  # 0.55 m.
    # Without a horizon the pose now is judged, and moving out is moving away from the line.
    assert departing(car(0.7, heading=0.05), horizon_s=0.0) == 1.0
    assert departing(car(0.7, heading=-0.05), horizon_s=0.0) == 0.0
    assert departing(car(0.5, heading=0.1), horizon_s=0.0) == 0.0


def on_line(speed, s):
    return OvalTrack(TrackConfig()).start_state(speed, s)


@pytest.mark.parametrize("state, expected", [
    (on_line(5.0, TURN_ENTRY - 2.5), 0.0),   # The expert's speed: 25/6 < 0.8 x 0.96 g.
    (on_line(5.0, TURN_ENTRY + 3.0), 0.0),
    (on_line(8.0, TURN_ENTRY - 7.5), 0.0),   # Time to brake to 4.9 m/s at the entry.
    (on_line(8.0, TURN_ENTRY - 2.5), 1.0),   # No longer.
    (on_line(7.0, TURN_ENTRY + 3.0), 1.0),   # In the turn above 6.7 m/s.
])
def test_it_flags_a_car_too_fast_for_the_turn_ahead(state, expected):
    assert departing(state, port="too_fast") == expected
    assert departing(state, grip_fraction=0.0, port="too_fast") == 0.0
    assert departing(state) == 0.0  # With the brake (the default) it is too_fast alone;
    stop = {"departure_grip_action": "stop"}
    assert departing(state, **stop) == expected  # with the stop, departing too.
    assert departing(state, port="too_fast", **stop) == expected
    assert departing(state, grip_fraction=0.0, **stop) == 0.0  # The lateral check: on the line.


def test_with_the_grip_action_brake_the_band_still_departs():
    outward, fast_and_outward = car(0.5, heading=0.1), on_line(8.0, TURN_ENTRY - 2.5)
    fast_and_outward[1:3] = [-6.5, -0.1]  # Half a metre outside the line, heading out.
    for state, flags in ((outward, (1.0, 0.0)), (fast_and_outward, (1.0, 1.0)),
                         (np.full(7, np.nan), (0.0, 0.0))):
        assert tuple(departing(state, port=p, departure_grip_action="brake")
                     for p in ("departing", "too_fast")) == flags


def drive_into_the_turn(grip_fraction, speed=8.0):
    """The largest lateral error (m) of a car held at ``speed`` by its throttle and steered by
    Stanley's law on the narrower oval (1.2 m half width) into its first turn, with the
    fail-safe stop (brake, Stanley's steering) while the monitor flags it; None: no monitor."""
    track, vehicle = OvalTrack(TrackConfig(width_m=2.4)), VehicleConfig()
    steering, params = FailSafeSteering(track, vehicle), vehicle_params(vehicle)
    monitor = grip_fraction is not None and TrackDepartureMonitor(
        track, MonitorConfig(departure_grip_fraction=grip_fraction), vehicle)
    state, worst = track.start_state(speed, TURN_ENTRY - 12.0), 0.0
    for _ in range(200):
        stop = monitor and (abs(monitor.predicted_lateral(state)[0]) > 0.48
                            or monitor.too_fast(state))
        throttle = -0.5 if stop else np.clip(speed - state[4] + 0.3, -1.0, 1.0)
        control = np.array([[np.clip(steering.steering(state), -1.0, 1.0), throttle]])
        state = vehicle_step(state[None], control, params, TICK_S, 5)[0]
        worst = max(worst, abs(float(track.frenet(state)[1])))
    return worst


def test_a_car_too_fast_for_a_turn_is_stopped_before_it_not_in_it():
    assert drive_into_the_turn(None) > 2.0                # Far off the track.
    assert 1.2 < drive_into_the_turn(0.0) < 2.0           # The lateral check: stopped too late.
    assert drive_into_the_turn(0.8) < 0.8                 # The grip check: on the track.


def test_the_departure_replay_finds_the_ticks_a_setting_changes(tmp_path, capsys):
    """Replayed on a drive's logged fixes and controls (python -m ebnn_drake.monitor_replay
    --departure): a car driven straight at 8 m/s towards the first turn is flagged first by
    the grip check; without it, later, by the lateral check."""
    import json

    from ebnn_drake.files import write_json
    from ebnn_drake.monitor_replay import main
    track, params = OvalTrack(TrackConfig()), vehicle_params(VehicleConfig())
    control = np.tile([0.0, 0.35], (60, 1))
    states = [track.start_state(8.0, 0.0)]
    for u in control[:-1]:
        states.append(vehicle_step(states[-1][None], u[None], params, TICK_S, 5)[0])
    np.savez(tmp_path / "log.npz", gps=np.array(states), control=control)
    write_json(tmp_path / "summary.json", {"track": {"straight_length_m": 15.0,
                                                     "radius_m": 6.0, "width_m": 3.0}})
    main(["--departure", str(tmp_path / "log.npz"), "departure_grip_fraction=0"])
    drive = json.loads(capsys.readouterr().out)["per_drive"][0]
    grip_first = drive["first_changed_tick"]
    assert grip_first is not None and states[grip_first][0] < TURN_ENTRY  # Before the turn.
    assert drive["flagged_default"] > drive["flagged_with_settings"] > 0
