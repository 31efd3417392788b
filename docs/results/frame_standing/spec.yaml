# MonitorConfig.frame_travel_min_speed_mps (0.05 m/s, the default from this commit on): the
# frame monitor's distance counts no speed below it, so a standing car's estimated speed (its
# fixes' noise) no longer adds up to frame_min_travel_m and flags its live frames as stale.
# Fixed before any drive: the grids of docs/results/grip_brake/other_ovals.yaml with the stands
# that showed it (tight and long, today's defaults: 24 of their 24 drives with a clean camera
# flagged while standing are there), each against the same drive in
# runs/campaigns/grip_brake_ovals. Rule: the flags on clean camera ticks fall to 0 and no drive
# criterion that held there fails.
#   ebnn-drake campaign --spec docs/results/frame_standing/spec.yaml --out runs/campaigns/frame_standing
name: frame_standing
learner_sets:
  - {name: s0, group: shipped_cpu, models: shipped/cpu}
  - {name: s1, group: shipped_cpu, models: shipped/cpu_s1}
  - {name: s2, group: shipped_cpu, models: shipped/cpu_s2}
drives:
  - name: tight
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: long
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    config: {track: {straight_length_m: 22.0, radius_m: 8.0}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
