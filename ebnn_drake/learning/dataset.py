"""Expert demonstrations on disk: chunked shards plus a manifest.

A dataset directory holds ``manifest.json`` and one ``episode_NNNNN.npz`` shard per episode
(an episode is ``laps_per_shard`` laps of the expert, see ebnn_drake.collect). Each shard has, per
20 Hz tick: ``time``, ``lap`` (global lap index), ``episode``, ``gps`` (measured, float32, 7),
``left``/``right`` (uint8, 64x128x3), ``label`` (the expert's action [steer, throttle]),
``executed`` (the action applied, = label unless recovery noise was on), ``state`` (true),
``gps_fault_present``/``left_fault_present``/``right_fault_present``.

Shards are written atomically and recorded in the manifest with their SHA-256 only once
complete, so an interrupted collection resumes with the next missing episode and a corrupt
or missing shard is named when read.
"""

import hashlib
import json
import os
from pathlib import Path

import numpy as np

from ebnn_drake.config import LEARNERS, TrackConfig
from ebnn_drake.files import write_json
from ebnn_drake.track import track_map

MANIFEST = "manifest.json"
FORMAT_VERSION = 1
FRAME_KEYS = ("time", "lap", "episode", *LEARNERS, "label", "executed", "state",
              *(f"{sensor}_fault_present" for sensor in LEARNERS))


class DatasetError(RuntimeError):
    """A dataset is missing, corrupt or inconsistent; the message says what to do."""


def _sha256(path):
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def shard_name(episode):
    return f"episode_{episode:05d}.npz"


class DatasetWriter:
    """Creates a dataset directory or reopens one to resume (same settings required; a key
    an older manifest's settings lack, at any depth, counts as its value in ``defaults``)."""

    def __init__(self, directory, settings, defaults=None):
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)
        path = self.directory / MANIFEST
        if path.exists():
            manifest = _read_manifest(path)
            saved = _with_defaults(manifest["settings"], defaults or {})
            if saved != settings:
                raise DatasetError(
                    f"{self.directory} holds a dataset collected with other settings "
                    f"({_diff(saved, settings)}); use another --out, or the same "
                    "settings to resume it")
        else:
            manifest = {"version": FORMAT_VERSION, "settings": settings, "shards": []}
            write_json(path, manifest)
        self.manifest = manifest

    def done_episodes(self):
        return {shard["episode"] for shard in self.manifest["shards"]}

    def record(self, shard):
        """Adds a written shard (the dict write_shard returned) to the manifest, atomically."""
        others = [s for s in self.manifest["shards"] if s["episode"] != shard["episode"]]
        self.manifest["shards"] = sorted(others + [shard], key=lambda s: s["episode"])
        write_json(self.directory / MANIFEST, self.manifest)


def write_shard(directory, episode, arrays, **info):
    """Writes one episode's arrays atomically; returns its manifest entry (not yet recorded:
    see DatasetWriter.record), with `info` added."""
    missing = set(FRAME_KEYS) - set(arrays)
    if missing:
        raise ValueError(f"shard arrays lack {sorted(missing)}")
    directory = Path(directory)
    name = shard_name(episode)
    tmp = directory / (name + ".tmp")
    with open(tmp, "wb") as f:
        np.savez(f, **{k: arrays[k] for k in FRAME_KEYS})  # Uncompressed: much faster to write.
    os.replace(tmp, directory / name)
    return {"file": name, "episode": episode, "frames": len(arrays["time"]),
            "sha256": _sha256(directory / name), **info}


def _with_defaults(saved, defaults):
    if not (isinstance(saved, dict) and isinstance(defaults, dict)):
        return saved
    return {**defaults, **{k: _with_defaults(v, defaults.get(k)) for k, v in saved.items()}}


def _diff(old, new):
    keys = sorted(k for k in set(old) | set(new) if old.get(k) != new.get(k))
    return ", ".join(f"{k}: {old.get(k)!r} -> {new.get(k)!r}" for k in keys) or "format"


def _read_manifest(path):
    try:
        manifest = json.loads(Path(path).read_text())
        if manifest.get("version") != FORMAT_VERSION:
            raise ValueError(f"format version {manifest.get('version')!r}")
        if not isinstance(manifest.get("settings"), dict) or not isinstance(
                manifest.get("shards"), list):
            raise TypeError("no settings or shards")
        return manifest
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise DatasetError(f"cannot read the dataset manifest {path}: {e}; collect again into a "
                           "new directory") from None


class Dataset:
    """A collected dataset; :func:`open_dataset` opens one."""

    def __init__(self, directory):
        self.directory = Path(directory)
        path = self.directory / MANIFEST
        if not path.exists():
            raise DatasetError(f"no dataset at {self.directory} (no {MANIFEST}); run "
                               f"`ebnn-drake collect --out {self.directory}` first")
        self.manifest = _read_manifest(path)
        if not self.manifest["shards"]:
            raise DatasetError(f"the dataset at {self.directory} has no complete episode yet; "
                               "run (or resume) `ebnn-drake collect` on it")
        self.settings = self.manifest["settings"]

    @property
    def config(self):
        """The run Config (as a dict) the data was collected with."""
        return self.settings["config"]

    @property
    def num_frames(self):
        return sum(shard["frames"] for shard in self.manifest["shards"])

    def episodes(self):
        return [shard["episode"] for shard in self.manifest["shards"]]

    def _shard(self, episode, keys):
        shard = next(s for s in self.manifest["shards"] if s["episode"] == episode)
        path = self.directory / shard["file"]
        hint = (f"rerun `ebnn-drake collect --out {self.directory}` with the same settings to "
                "collect that episode again")
        if not path.exists():
            raise DatasetError(f"dataset shard {path} is missing; {hint}")
        if _sha256(path) != shard["sha256"]:
            raise DatasetError(f"dataset shard {path} is corrupt (checksum mismatch); {hint}")
        with np.load(path) as data:
            return {key: data[key] for key in keys}

    def track_maps(self, episodes=None):
        """(N, 3) float32 [straight_length_m, radius_m, width_m] of the oval each frame of
        `episodes` (default all) was driven on: its shard's ``track``, or (shards written
        before tracks were recorded, and datasets of one oval) the dataset config's."""
        default = self.config.get("track", {})
        chosen = self.episodes() if episodes is None else list(episodes)
        shards = {s["episode"]: s for s in self.manifest["shards"]}
        return np.concatenate([
            np.tile(track_map(TrackConfig(**shards[e].get("track", default))).astype(np.float32),
                    (shards[e]["frames"], 1)) for e in chosen])

    def load(self, keys=FRAME_KEYS, episodes=None):
        """{key: array} of all frames of `episodes` (default all), concatenated in order."""
        unknown = set(keys) - set(FRAME_KEYS)
        if unknown:
            raise KeyError(f"unknown dataset keys {sorted(unknown)}; known: {FRAME_KEYS}")
        chosen = self.episodes() if episodes is None else list(episodes)
        parts = [self._shard(episode, keys) for episode in chosen]
        return {key: np.concatenate([p[key] for p in parts]) for key in keys}


def stack_history(readings, new_sequence, count):
    """Each of the time-ordered ``readings`` (N, ..., C) with the ``count - 1`` before it,
    stacked along the last axis newest first: (N, ..., C * count). Where ``new_sequence`` (N,)
    is True (an episode's first tick) a sequence starts: older readings than its first are
    that first one, as the ReadingHistory system gives at the start of a run."""
    if count == 1:
        return readings
    index = np.arange(len(readings))
    start = np.maximum.accumulate(np.where(new_sequence, index, 0))
    return np.concatenate([readings[np.maximum(index - j, start)] for j in range(count)], -1)


def open_dataset(directory):
    return Dataset(directory)


def forget_missing_shards(directory):
    """Drops manifest entries whose shard file is missing or corrupt, so that a resumed
    collection writes them again; returns the episodes dropped."""
    directory = Path(directory)
    manifest = _read_manifest(directory / MANIFEST)
    bad = [s["episode"] for s in manifest["shards"] if not (directory / s["file"]).exists()
           or _sha256(directory / s["file"]) != s["sha256"]]
    manifest["shards"] = [s for s in manifest["shards"] if s["episode"] not in bad]
    write_json(directory / MANIFEST, manifest)
    return bad
