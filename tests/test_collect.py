"""Collection: shards and manifest, resume after an interruption, corrupt shards named."""

import numpy as np
import pytest

from ebnn_drake import collect as collect_module
from ebnn_drake.learning.dataset import FRAME_KEYS, DatasetError, DatasetWriter, open_dataset


@pytest.fixture(scope="module")
def collected(tmp_path_factory, small):
    """Two one-lap episodes, the second with recovery noise, interrupted after the first."""
    out = tmp_path_factory.mktemp("data")
    real = collect_module.collect_episode
    calls = []

    def interrupted(config, episode, *args, **kwargs):
        calls.append(episode)
        if len(calls) == 2:
            raise KeyboardInterrupt  # Killed while collecting episode 1.
        return real(config, episode, *args, **kwargs)

    collect_module.collect_episode = interrupted
    try:
        with pytest.raises(KeyboardInterrupt):
            collect_module.collect(small, 2, out, laps_per_shard=1, recovery_std=0.3,
                                   workers=1, progress=False)
        first = open_dataset(out).manifest["shards"][0]["sha256"]
        collect_module.collect(small, 2, out, laps_per_shard=1, recovery_std=0.3,
                               workers=1, progress=False)
    finally:
        collect_module.collect_episode = real
    return out, calls, first


def test_resume_collects_only_what_is_missing(collected):
    out, calls, first_sha = collected
    assert calls == [0, 1, 1]
    dataset = open_dataset(out)
    assert dataset.episodes() == [0, 1]
    assert dataset.manifest["shards"][0]["sha256"] == first_sha  # Episode 0 kept as it was.


def test_frames_are_aligned_and_labelled(collected):
    data = open_dataset(collected[0]).load()
    assert set(data) == set(FRAME_KEYS)
    n = len(data["time"])
    assert data["left"].shape == (n, 64, 128, 3) and data["left"].dtype == np.uint8
    assert np.isfinite(data["label"]).all() and np.all(np.abs(data["label"]) <= 1)
    clean, noisy = data["episode"] == 0, data["episode"] == 1
    np.testing.assert_array_equal(data["executed"][clean], data["label"][clean])
    assert np.abs(data["executed"][noisy, 0] - data["label"][noisy, 0]).max() > 0.05
    assert set(np.unique(data["lap"][noisy])) <= {1, 2}  # Global lap index.
    # GPS is the state at the same tick plus small noise.
    assert np.abs(data["gps"][:, :2] - data["state"][:, :2]).max() < 0.15
    assert not np.array_equal(data["left"], data["right"])


def test_corrupt_shard_is_named_and_recollected(collected, small, tmp_path):
    out = collected[0]
    corrupt = tmp_path / "corrupt"
    corrupt.mkdir()
    for f in out.iterdir():
        (corrupt / f.name).write_bytes(f.read_bytes())
    shard = corrupt / "episode_00001.npz"
    data = bytearray(shard.read_bytes())
    data[len(data) // 2] ^= 0xFF
    shard.write_bytes(data)
    with pytest.raises(DatasetError, match="episode_00001.npz is corrupt"):
        open_dataset(corrupt).load(["label"])
    shard.unlink()
    with pytest.raises(DatasetError, match="episode_00001.npz is missing"):
        open_dataset(corrupt).load(["label"])
    (corrupt / "episode_00000.npz").unlink()
    collect_module.collect(small, 2, corrupt, laps_per_shard=1, recovery_std=0.3,
                           workers=2, progress=False)  # Both again, in parallel processes.
    again, original = open_dataset(corrupt).load(), open_dataset(out).load()
    for key in ("label", "gps", "left"):
        np.testing.assert_array_equal(again[key], original[key])  # Reproducible.


def test_other_settings_do_not_mix(collected):
    with pytest.raises(DatasetError, match="other settings"):
        DatasetWriter(collected[0], {"laps": 7})


def test_a_setting_added_since_resumes_at_its_default(tmp_path):
    DatasetWriter(tmp_path, {"laps": 7, "config": {"gps": {"position_noise_m": 0.005}}})
    defaults = {"config": {"gps": {"position_noise_m": 0.005, "drift_rate_mps": 0.2}}}
    DatasetWriter(tmp_path, {"laps": 7, "config": defaults["config"]}, defaults)
    changed = {"config": {"gps": {"position_noise_m": 0.005, "drift_rate_mps": 0.5}}}
    with pytest.raises(DatasetError, match="other settings"):
        DatasetWriter(tmp_path, {"laps": 7, **changed}, defaults)


def test_missing_dataset_says_what_to_do(tmp_path):
    with pytest.raises(DatasetError, match="ebnn-drake collect"):
        open_dataset(tmp_path / "nothing")


def test_random_start_spreads_the_episodes_over_the_lap(small, tmp_path):
    from ebnn_drake.track import OvalTrack
    manifest = collect_module.collect(small, 2, tmp_path, laps_per_shard=1, progress=False,
                                      random_start=True)
    track = OvalTrack(small.track)
    starts = [s["start_progress_m"] for s in manifest["shards"]]
    assert manifest["settings"]["random_start"] and len(set(starts)) == 2
    for shard, start in zip(manifest["shards"], starts):
        first = np.load(tmp_path / shard["file"])["state"][0]
        assert track.frenet(first)[0] == pytest.approx(start, abs=1e-3)
        assert first[4] == 0.0  # From rest, like every run.


def test_start_offsets_put_each_episode_off_the_line_and_turned(small, tmp_path):
    """Standing starts away from the centre line (as after a fail-safe stop), within the
    bounds, each episode its own, recorded in the shard."""
    from ebnn_drake.track import OvalTrack
    manifest = collect_module.collect(small, 2, tmp_path, laps_per_shard=1, progress=False,
                                      random_start=True, start_offset=(0.4, 0.3))
    track = OvalTrack(small.track)
    assert manifest["settings"]["start_offset"] == [0.4, 0.3]
    offsets = set()
    for shard in manifest["shards"]:
        lateral, heading = shard["start_lateral_offset_m"], shard["start_heading_offset_rad"]
        assert abs(lateral) <= 0.4 and abs(heading) <= 0.3
        offsets.add((lateral, heading))
        first = np.load(tmp_path / shard["file"])["state"][0]
        s, e, heading_error = track.frenet(first)
        assert (s, e, heading_error) == pytest.approx((shard["start_progress_m"], lateral,
                                                       heading), abs=1e-3)
        assert first[4] == 0.0
    assert len(offsets) == 2


def test_random_tracks_drive_each_episode_on_its_own_oval(small, tmp_path):
    """Each episode's oval is drawn within the bounds and recorded in its shard; the expert
    drove that oval (the first state is where the start says on it), and every frame
    carries its oval's map (Dataset.track_maps)."""
    from ebnn_drake.config import TrackConfig
    from ebnn_drake.track import OvalTrack
    bounds = [5.0, 7.0, 4.5, 5.5, 2.5, 3.5]
    manifest = collect_module.collect(small, 2, tmp_path, laps_per_shard=1, progress=False,
                                      random_start=True, random_track=bounds)
    assert manifest["settings"]["random_track"] == bounds
    maps, row = open_dataset(tmp_path).track_maps(), 0
    for shard in manifest["shards"]:
        track = TrackConfig(**shard["track"])
        values = [track.straight_length_m, track.radius_m, track.width_m]
        assert all(lo <= v <= hi for v, lo, hi in zip(values, bounds[::2], bounds[1::2]))
        first = np.load(tmp_path / shard["file"])["state"][0]
        s, lateral, _ = OvalTrack(track).frenet(first)
        assert (s, lateral) == pytest.approx((shard["start_progress_m"], 0.0), abs=1e-3)
        assert np.allclose(maps[row:row + shard["frames"]], values)
        row += shard["frames"]
    assert row == len(maps)
    assert manifest["shards"][0]["track"] != manifest["shards"][1]["track"]
    with pytest.raises(ValueError, match="random_track"):
        collect_module.collect(small, 2, tmp_path / "bad", random_track=[9.0, 8.0, 4, 5, 2, 3])


def test_a_start_offset_off_the_track_is_a_config_error(small):
    import dataclasses

    from ebnn_drake.config import ConfigError
    with pytest.raises(ConfigError, match="start_lateral_offset_m"):
        dataclasses.replace(small, start_lateral_offset_m=-0.5 * small.track.width_m).validate()
