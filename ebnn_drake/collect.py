"""Expert demonstrations: ``ebnn-drake collect`` drives the expert and writes a dataset.

Each episode drives ``laps_per_shard`` laps with its own seed (config.seed + episode), from
rest at the start line or (``random_start``) at a seeded random place on the lap, and becomes
one shard (see ebnn_drake.learning.dataset); rerunning
with the same output directory and settings resumes with the episodes still missing (and
re-collects any whose shard went missing or corrupt).
"""

import dataclasses
import math

import numpy as np
from pydrake.systems.framework import DiagramBuilder
from tqdm import tqdm

from ebnn_drake import builder as b
from ebnn_drake.config import LEARNERS, Config, TrackConfig
from ebnn_drake.learning.dataset import DatasetWriter, forget_missing_shards, write_shard
from ebnn_drake.parallel import in_parallel
from ebnn_drake.simulation import simulate, tick_logs
from ebnn_drake.systems.action_perturbation import ActionPerturbation
from ebnn_drake.track import OvalTrack


def _episode_arrays(logs, simulator, episode, first_lap):
    """The shard arrays of a finished episode: one row per tick with a computed label."""
    arrays = tick_logs(logs, simulator.get_context())
    n = len(arrays["time"]) - 1  # The last tick's action was never computed.
    images = logs.images
    return {
        "time": arrays["time"][:n],
        "lap": (first_lap + np.floor(arrays["progress"][:n, 0] + 1e-9)).astype(np.int32),
        "episode": np.full(n, episode, np.int32),
        "gps": arrays["gps"][:n].astype(np.float32),
        "left": np.stack(images.images["left"][:n]),
        "right": np.stack(images.images["right"][:n]),
        "label": arrays["label"][:n].astype(np.float32),
        "executed": arrays["control"][:n].astype(np.float32),
        "state": arrays["state"][:n].astype(np.float32),
        **{f"{s}_fault_present": arrays[f"{s}_fault_present"][:n, 0].astype(np.uint8)
           for s in LEARNERS},
    }


def collect_episode(config, episode, laps, scenario="clean", recovery_std=(0.0, 0.0)):
    """Simulates one episode of the expert; returns (shard arrays, RunOutcome)."""
    config = dataclasses.replace(config, seed=config.seed + episode)
    builder = DiagramBuilder()
    world = b.add_world(builder, config, scenario)
    expert = b.add_expert(builder, world)
    perturb = builder.AddNamedSystem(
        "action_perturbation", ActionPerturbation(recovery_std, seed=config.seed))
    builder.Connect(expert.GetOutputPort("control"), perturb.GetInputPort("control"))
    b.connect_controller(builder, world, perturb.GetOutputPort("perturbed"))
    logs = b.add_logs(builder, world, {"label": expert.GetOutputPort("control"),
                                       "control": perturb.GetOutputPort("perturbed")},
                      keep_images=True)
    simulator, outcome, _, _ = simulate(builder.Build(), world, laps, progress=False)
    return _episode_arrays(logs, simulator, episode, episode * laps), outcome


def episode_start(config, episode, random_start, start_offset=(0.0, 0.0), random_track=()):
    """The config of an episode's track and start pose: the config's oval, or (random_track
    = [straight min, max, radius min, max, width min, max] in metres) one drawn uniformly
    within those bounds; its arc length 0, or (random_start) uniform over the lap; and its
    lateral and heading offsets from the centre line, uniform within +-start_offset =
    (metres, radians); each seeded by the episode."""
    changes = {}
    if random_track:
        low, high = np.reshape(random_track, (3, 2)).T
        straight, radius, width = np.random.default_rng([config.seed, episode, 3]).uniform(
            low, high)
        config = dataclasses.replace(config, track=TrackConfig(
            float(straight), float(radius), float(width)))
    if random_start:
        lap = OvalTrack(config.track).lap_length
        changes["start_progress_m"] = float(
            np.random.default_rng([config.seed, episode, 1]).uniform(0.0, lap))
    if any(start_offset):
        lateral, heading = np.random.default_rng([config.seed, episode, 2]).uniform(-1.0, 1.0, 2)
        changes["start_lateral_offset_m"] = float(lateral * start_offset[0])
        changes["start_heading_offset_rad"] = float(heading * start_offset[1])
    return dataclasses.replace(config, **changes).validate()


def _collect_shard(config, episode, laps, scenario, recovery_std, out_dir, random_start,
                   start_offset, random_track):
    """Worker: simulates one episode and writes its shard; returns the manifest entry."""
    std = recovery_std if episode % 2 else 0.0
    config = episode_start(config, episode, random_start, start_offset, random_track)
    arrays, outcome = collect_episode(config, episode, laps, scenario, (std, 0.0))
    if outcome.crashed:
        raise RuntimeError(f"the expert crashed in episode {episode} at "
                           f"t={outcome.crash_time_s:.1f} s; lower --recovery-std")
    return write_shard(out_dir, episode, arrays, laps=laps, recovery_steer_std=std,
                       seed=config.seed + episode, start_progress_m=config.start_progress_m,
                       start_lateral_offset_m=config.start_lateral_offset_m,
                       start_heading_offset_rad=config.start_heading_offset_rad,
                       track=dataclasses.asdict(config.track))


def collect(config, laps, out_dir, laps_per_shard=5, scenario="clean", recovery_std=0.0,
            workers=1, progress=True, random_start=False, start_offset=(0.0, 0.0),
            random_track=()):
    """Collects `laps` laps of expert data into `out_dir` (resuming); returns the manifest.

    ``recovery_std`` is the steering noise (std of the OU process) on the executed action,
    applied on odd episodes only, so half the data is the expert's own line. Episodes are
    independent, so ``workers`` > 1 processes may collect them in parallel; the default, 1,
    runs everything in this process (faster on 2 cores: docs/design.md §9).

    ``random_start`` starts each episode from rest at a seeded random place on the lap instead
    of the start line: launches from the start line alone taught the camera nets the start
    line's images as "full throttle" (docs/design.md §8). ``start_offset`` = (metres,
    radians) starts each episode off the centre line and turned, uniformly within those
    bounds: standing starts away from the line, like the car's after a fail-safe stop.
    ``random_track`` (6 bounds, see episode_start) drives each episode on its own oval, so
    that the learners see more than one (a GPS net trained on them reads the track as an
    input: GpsNet).
    """
    random_track = [float(v) for v in random_track]
    if random_track and (len(random_track) != 6 or any(
            lo > hi or lo <= 0 for lo, hi in zip(random_track[::2], random_track[1::2]))):
        raise ValueError(f"random_track takes [straight min, max, radius min, max, width min, "
                         f"max], each 0 < min <= max, in metres; got {random_track}")
    episodes = math.ceil(laps / laps_per_shard)
    settings = {"config": dataclasses.asdict(config), "laps": laps,
                "laps_per_shard": laps_per_shard, "scenario": scenario,
                "recovery_steer_std": recovery_std, "recovery_episodes": "odd",
                "random_start": random_start, "start_offset": [float(v) for v in start_offset],
                "random_track": random_track}
    # Settings added since a dataset was collected had their defaults then.
    defaults = {"config": dataclasses.asdict(Config()), "start_offset": [0.0, 0.0],
                "random_track": []}
    writer = DatasetWriter(out_dir, settings, defaults)
    if writer.manifest["shards"]:
        forget_missing_shards(out_dir)
        writer = DatasetWriter(out_dir, settings, defaults)
    todo = [e for e in range(episodes) if e not in writer.done_episodes()]
    frames = sum(s["frames"] for s in writer.manifest["shards"])
    jobs = [{"config": config, "episode": e, "laps": laps_per_shard, "scenario": scenario,
             "recovery_std": recovery_std, "out_dir": out_dir, "random_start": random_start,
             "start_offset": start_offset, "random_track": random_track}
            for e in todo]
    with tqdm(total=episodes * laps_per_shard, initial=(episodes - len(todo)) * laps_per_shard,
              unit="lap", desc="collecting", disable=not progress) as bar:
        bar.set_postfix(frames=frames)
        for _, shard, _ in in_parallel(_collect_shard, jobs, workers):
            writer.record(shard)
            frames += shard["frames"]
            bar.update(laps_per_shard)
            bar.set_postfix(frames=frames)
    return writer.manifest
