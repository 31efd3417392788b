import numpy as np
import pytest

from ebnn_drake.config import TrackConfig
from ebnn_drake.track import OvalTrack, unwrap_progress

OVALS = [TrackConfig(), TrackConfig(10.0, 5.0, 2.5), TrackConfig(30.0, 10.0, 4.0)]


@pytest.mark.parametrize("config", OVALS)
def test_lap_length_and_round_trip(config):
    track = OvalTrack(config)
    assert track.lap_length == pytest.approx(2 * config.straight_length_m
                                             + 2 * np.pi * config.radius_m)
    s = np.linspace(0, track.lap_length, 200, endpoint=False)
    for lateral in (-1.0, 0.0, 0.7):
        s_back, e, tangent = track.project(track.point(s, lateral))
        np.testing.assert_allclose(s_back, s, atol=1e-9)
        np.testing.assert_allclose(e, lateral, atol=1e-9)
        np.testing.assert_allclose(np.cos(tangent - track.tangent_angle(s)), 1.0, atol=1e-9)


@pytest.mark.parametrize("config", OVALS)
def test_tangent_is_derivative_of_centre_line(config):
    track = OvalTrack(config)
    s = np.linspace(0.1, track.lap_length - 0.1, 97)
    d = (track.point(s + 1e-6) - track.point(s - 1e-6)) / 2e-6
    angle_error = np.angle(np.exp(1j * (np.arctan2(d[:, 1], d[:, 0]) - track.tangent_angle(s))))
    np.testing.assert_allclose(angle_error, 0.0, atol=1e-6)
    # Curvature = d(tangent)/ds; the laps run counter-clockwise (left turns, positive).
    turn = np.angle(np.exp(1j * (track.tangent_angle(s + 1e-4) - track.tangent_angle(s - 1e-4))))
    np.testing.assert_allclose(track.curvature(s), turn / 2e-4, atol=1e-6)
    assert np.all(track.curvature(s) >= 0) and np.any(track.curvature(s) > 0)


def test_frenet_and_heading_error():
    track = OvalTrack()
    s, e, heading = track.frenet(np.array([3.0, -6.5, 0.2]))
    assert (s, e, heading) == pytest.approx((3.0, -0.5, 0.2))
    assert track.on_track([3.0, -6.5]) and not track.on_track([3.0, -8.0])


def test_unwrap_progress_across_the_start_line():
    track = OvalTrack()
    s = np.mod(np.linspace(60.0, 60.0 + 2.5 * track.lap_length, 500), track.lap_length)
    np.testing.assert_allclose(unwrap_progress(s, track.lap_length)[-1], 2.5 * track.lap_length)
