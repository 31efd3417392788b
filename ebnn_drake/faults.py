"""Sensor fault types, named scenarios (fault windows), and the per-tick intermittency draw.

A sensor's fault input port carries ``[code, probability]``: ``code`` is a GpsFault or
CameraFault value (0 = healthy) and ``probability`` the chance that the fault is present on a
given 20 Hz tick (the paper's faults are frequent but not constant).
"""

import copy
from dataclasses import dataclass, field
from enum import IntEnum
from pathlib import Path

import numpy as np

from ebnn_drake.config import LEARNERS, TICK_S, YAML_ERRORS


class GpsFault(IntEnum):
    NONE = 0
    JUMP = 1      # Position replaced by a uniform sample off the track (the paper's fault).
    FREEZE = 2    # The fix stops updating (stale position and velocity).
    DROPOUT = 3   # The receiver outputs NaN.
    DRIFT = 4     # A position bias growing linearly from the window's onset.
    NOISE = 5     # Large white noise on the position and yaw.


class CameraFault(IntEnum):
    NONE = 0
    BARS = 1      # Rows of gray bars (periodic electromagnetic interference; the paper's).
    BLACKOUT = 2  # All-black frame.
    FROZEN = 3    # The frame stops updating.
    BLUR = 4      # Box-blurred frame.
    OVEREXPOSURE = 5  # Pixel values multiplied by a gain, clipped at 255.
    NOISE = 6     # Additive Gaussian pixel noise.


FAULT_PORT_SIZE = 2  # [code, probability]


def tick_index(time_s):
    """The 20 Hz tick a time belongs to (robust to floating-point tick times)."""
    return int(np.floor(time_s / TICK_S + 1e-6))


# The tick_rng stream of each system that draws per tick, so that no two draw alike.
STREAMS = {"gps": 0, "gps_drift": 1, "left": 101, "right": 102, "action_perturbation": 200}


def tick_rng(seed, stream, time_s, draw=0):
    """A generator that depends only on (seed, stream, tick): re-evaluating a port within a tick
    gives the same draw, and runs are reproducible. ``draw`` > 0: another independent draw of
    the same tick (0: the fault's)."""
    extra = [int(draw)] if draw else []  # Draw 0's key is the one before draws existed.
    return np.random.default_rng([int(seed), int(stream), tick_index(time_s), *extra])


def fault_present(fault, rng):
    """(code, present) for a fault port value [code, probability] and this tick's generator."""
    code, probability = round(float(fault[0])), float(fault[1])
    present = code != 0 and rng.random() < probability
    return code, present


# --- Scenarios -----------------------------------------------------------------------------

SENSORS = LEARNERS
_FAULTS_BY_SENSOR = {"gps": GpsFault, "left": CameraFault, "right": CameraFault}


def fault_name(sensor, code):
    """The scenario name ("jump", "bars", ...) of a sensor's fault code."""
    return _FAULTS_BY_SENSOR[sensor](round(float(code))).name.lower()


class ScenarioError(ValueError):
    """An unknown scenario name or an invalid scenario file; the message says what to do."""


@dataclass
class FaultWindow:
    """One fault on one sensor over [start, end) in laps completed or seconds.

    In laps, ``start: 4, end: 6`` is the paper's "laps 5-6" (from 4 completed laps to 6).
    """

    sensor: str = "gps"
    fault: str = "jump"
    start: float = 0.0
    end: float = 0.0
    unit: str = "laps"
    probability: float = 1.0

    def code(self):
        return _FAULTS_BY_SENSOR[self.sensor][self.fault.upper()].value

    def validate(self, where):
        if self.sensor not in SENSORS:
            raise ScenarioError(f"{where}: sensor must be one of {SENSORS}, got {self.sensor!r}")
        names = [f.name.lower() for f in _FAULTS_BY_SENSOR[self.sensor] if f.value]
        if self.fault.lower() not in names:
            raise ScenarioError(
                f"{where}: fault for {self.sensor} must be one of {names}, got {self.fault!r}")
        if self.unit not in ("laps", "seconds"):
            raise ScenarioError(f"{where}: unit must be 'laps' or 'seconds', got {self.unit!r}")
        if not 0.0 <= self.probability <= 1.0:
            raise ScenarioError(f"{where}: probability must be in [0, 1], got {self.probability}")
        if not self.end > self.start:
            raise ScenarioError(f"{where}: end ({self.end}) must be after start ({self.start})")


@dataclass
class Scenario:
    """A named list of fault windows, and the number of laps the scenario is meant to run."""

    name: str = "clean"
    laps: int = 10
    windows: list[FaultWindow] = field(default_factory=list)

    def validate(self):
        for i, window in enumerate(self.windows):
            window.validate(f"scenario {self.name!r} window {i}")
        return self

    def lap_blocks(self):
        """Consecutive lap ranges [(first, last, set of faulted sensors)] (1-based, inclusive)
        for lap-indexed windows: the blocks of the paper's Table I."""
        faulted = [frozenset(w.sensor for w in self.windows
                             if w.unit == "laps" and w.start <= lap < w.end)
                   for lap in range(self.laps)]
        blocks = []
        for lap, sensors in enumerate(faulted, start=1):
            if blocks and blocks[-1][2] == sensors:
                blocks[-1] = (blocks[-1][0], lap, sensors)
            else:
                blocks.append((lap, lap, sensors))
        return blocks


# The paper's probability is not given: "frequent noise, but not always".
PAPER_FAULT_PROBABILITY = 0.7


def _after_four(sensor, fault, laps=17):
    return Scenario(f"{sensor}_after_4", laps, [
        FaultWindow(sensor, fault, 4, 1e6, "laps", PAPER_FAULT_PROBABILITY)])


BUILTIN_SCENARIOS = {
    "clean": Scenario("clean", 10, []),
    # Paper §V: laps 1-4 clean, 5-6 GPS, 7-8 clean, 9-10 left, 11-12 clean, 13-14 both, 15-17.
    "paper": Scenario("paper", 17, [
        FaultWindow("gps", "jump", 4, 6, "laps", PAPER_FAULT_PROBABILITY),
        FaultWindow("left", "bars", 8, 10, "laps", PAPER_FAULT_PROBABILITY),
        FaultWindow("left", "bars", 12, 14, "laps", PAPER_FAULT_PROBABILITY),
        FaultWindow("right", "bars", 12, 14, "laps", PAPER_FAULT_PROBABILITY)]),
    # Paper §V, experiment 2: one learner alone, its sensor corrupted after 4 clean laps.
    "gps_after_4": _after_four("gps", "jump"),
    "left_after_4": _after_four("left", "bars"),
    "right_after_4": _after_four("right", "bars"),
}


# A fault stretch (the fault_matrix campaign): a clean lap's worth of driving, faults on
# the named sensors over [STRETCH_S), then clean driving to the end of STRETCH_LAPS laps.
STRETCH_PREFIX = "stretch:"
STRETCH_S = (15.0, 25.0)
STRETCH_LAPS = 3


def stretch_scenario(spec):
    """The Scenario of a name ``stretch:<sensor>=<fault>[,<sensor>=<fault>...][@<p>][/<start>-<end>]``,
    e.g. ``stretch:gps=freeze,left=bars@0.7`` (p = 1 if not given; the faults over
    STRETCH_S seconds unless ``/<start>-<end>`` gives others, e.g. ``/0-10``: from the start)."""
    body, _, window = spec[len(STRETCH_PREFIX):].partition("/")
    body, _, probability = body.partition("@")
    try:
        span = tuple(float(t) for t in window.split("-")) if window else STRETCH_S
        if len(span) != 2:
            raise ValueError
        pairs = [item.split("=") for item in body.split(",")]
        windows = [FaultWindow(sensor, fault, *span, "seconds",
                               float(probability) if probability else 1.0)
                   for sensor, fault in pairs]
    except ValueError:
        raise ScenarioError(f"bad stretch scenario {spec!r}: write stretch:<sensor>=<fault>"
                            "[,<sensor>=<fault>...][@<probability>][/<start s>-<end s>], e.g. "
                            "stretch:gps=freeze,left=bars@0.7 or stretch:gps=jump/0-10") from None
    name = "_".join(["stretch", *(f"{w.sensor}-{w.fault}" for w in windows),
                     f"p{windows[0].probability:g}"]  # A file name, for the results.
                    + ([f"t{span[0]:g}-{span[1]:g}"] if window else []))
    return Scenario(name, STRETCH_LAPS, windows).validate()


def load_scenario(name_or_path):
    """A built-in scenario by name, a fault stretch (stretch_scenario), or a Scenario from a
    YAML file."""
    if name_or_path in BUILTIN_SCENARIOS:
        return copy.deepcopy(BUILTIN_SCENARIOS[name_or_path])
    if name_or_path.startswith(STRETCH_PREFIX):
        return stretch_scenario(name_or_path)
    path = Path(name_or_path)
    if path.suffix not in (".yaml", ".yml") or not path.is_file():
        raise ScenarioError(
            f"unknown scenario {name_or_path!r}: use one of {sorted(BUILTIN_SCENARIOS)}, "
            f"{STRETCH_PREFIX}<sensor>=<fault>[,...][@<p>] or the path of a scenario YAML file")
    from pydrake.common.yaml import yaml_load_typed  # Here: learning/ runs without Drake.
    try:
        scenario = yaml_load_typed(schema=Scenario, filename=str(path))
    except YAML_ERRORS as e:
        raise ScenarioError(f"invalid scenario {path}: {' '.join(str(e).split())}") from None
    return scenario.validate()
