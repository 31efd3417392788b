"""The expert on several ovals, cameras rendering: ``python benchmarks/ovals.py [laps]``.

Prints one JSON line per oval; the expert should not crash, keep its mean speed within 5% of
the target and its RMS lateral error under 0.25 m, at a realtime factor of 5 or more.
"""

import json
import sys
import tempfile

from ebnn_drake.config import Config, TrackConfig
from ebnn_drake.run import drive

OVALS = [TrackConfig(), TrackConfig(10.0, 5.0, 2.5), TrackConfig(30.0, 10.0, 4.0),
         TrackConfig(20.0, 7.0, 3.0), TrackConfig(10.0, 10.0, 2.5), TrackConfig(30.0, 5.0, 4.0)]
KEYS = ("laps_completed", "crashed", "mean_speed_mps", "rms_lateral_error_m",
        "max_abs_lateral_error_m", "realtime_factor", "expert_solve_ms_p50")

if __name__ == "__main__":
    laps = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    for track in OVALS:
        with tempfile.TemporaryDirectory() as out:
            summary = drive(Config(track=track), "expert", laps, out_dir=out, progress=False,
                            replay=False)
        print(json.dumps({"track": summary["track"], **{k: summary[k] for k in KEYS}}),
              flush=True)
