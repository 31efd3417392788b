"""The clean spread of the GPS monitor's ramp test (window_ramps_m), measured before it was
wired in: the monitor (the defaults of b3fc829, no ramp test) replayed on every logged drive
without a GPS fault, each distinct fix stream once (drives of one seed share their noise
until they part), recording the offsets it tests on each tick. JSON on stdout:

    python docs/results/gps_ramp/calibrate.py 'runs/campaigns/[!g]*/drives/*/*/*/log.npz' \
        'runs/campaigns/grip*/drives/*/*/*/log.npz'   # All but gps_ramp_unseen9 (held out).

- the walk ratio that makes the ramps' clean 99.9th percentile the flattest over n = 1 .. 39
  on full windows (41 offsets; the dead reckoning's random walk per fix, in units of one fix's noise),
- at the rounded ratio and n <= MonitorConfig.gps_ramp_fixes, the statistic's median, 99.99th
  percentile and maximum over the ticks with at least 10 fixes in the window, and the limit:
  that maximum with the shift limit's room (45 / 35), as for the newest-fix limit.
"""

import glob
import hashlib
import json
import sys

import numpy as np

from ebnn_drake.config import TICK_S, MonitorConfig
from ebnn_drake.systems.gps_innovation_monitor import (
    OWN,
    GpsInnovationMonitor,
    _ramps,
    window_ramps_m,
)


class RecordingMonitor(GpsInnovationMonitor):
    """The monitor, keeping the offsets of each tick's window test (the OWN chain's)."""

    def __init__(self):
        super().__init__(MonitorConfig(gps_max_ramp_m=0.0))
        self.windows = {}

    def _shifted(self, history, placing, fix, entry, chain=OWN):
        if chain == OWN:
            kept = history[placing]
            self.windows[self._tick] = np.vstack([kept[:, :2] - kept[:, OWN:OWN + 2],
                                                  fix[:2] - entry[:2]])
        return super()._shifted(history, placing, fix, entry, chain)

    def _update(self, context, discrete_state):
        self._tick = round(context.get_time() / TICK_S)
        super()._update(context, discrete_state)


def windows(log):
    monitor = RecordingMonitor()
    context = monitor.CreateDefaultContext()
    for k, fix in enumerate(log["gps"]):
        context.SetTime(k * TICK_S)
        monitor.GetInputPort("gps").FixValue(context, fix)
        monitor.GetInputPort("control").FixValue(context, log["control"][k - 1] if k else
                                                 np.zeros(2))
        context.SetDiscreteState(monitor.EvalUniquePeriodicDiscreteUpdate(context).value())
    return list(monitor.windows.values())


def clean_windows(paths):
    streams, out = set(), []
    for path in sorted(paths):
        log = np.load(path)
        if log["gps_fault"][:, 0].any():
            continue
        key = hashlib.sha1(log["gps"].tobytes()).hexdigest()
        if key not in streams:
            streams.add(key)
            out += windows(log)
    return len(streams), out


def flattest_walk(full):
    """The walk ratio (0 .. 0.5) whose normalised ramps have the flattest clean 99.9th
    percentile over n (full: the unnormalised ramps of full windows, (windows, 39))."""
    unit = _ramps(41, 39, 0.0)
    tails = np.cumsum(unit[:, ::-1], axis=1)[:, ::-1][:, 1:]
    spread = (tails ** 2).sum(axis=1)
    ratios = np.r_[0.0, np.geomspace(0.005, 0.5, 200)]
    flatness = [np.ptp(np.log(np.percentile(full / np.sqrt(1 + r ** 2 * spread), 99.9, axis=0)))
                for r in ratios]
    return float(ratios[int(np.argmin(flatness))])


def main(patterns):
    drives, found = clean_windows({p for pattern in patterns for p in glob.glob(pattern)})
    full = np.array([window_ramps_m(o, 39, 0.0)[:39] for o in found if len(o) == 41])
    walk = flattest_walk(full)
    fixes, ratio = MonitorConfig.gps_ramp_fixes, round(walk, 1)
    values = np.array([window_ramps_m(o, fixes, ratio).max() for o in found if len(o) >= 10])
    print(json.dumps({
        "streams": drives, "full_windows": len(full), "ticks": len(values),
        "flattest_walk": round(walk, 3), "walk": ratio, "fixes": fixes,
        "median_mm": round(1e3 * np.median(values), 1),
        "p99.99_mm": round(1e3 * np.percentile(values, 99.99), 1),
        "max_mm": round(1e3 * values.max(), 1),
        "limit_mm": round(1e3 * values.max() * 45 / 35, 1)}, indent=1))


if __name__ == "__main__":
    main(sys.argv[1:])
