# After grip_brake's rule made departure_grip_action "brake" the default (spec.yaml, paper.yaml),
# a further check, fixed before any drive of it: the learners that overspeed most, shipped/cpu
# (trained on the default oval alone; training seeds 0-2) on docs/results/other_tracks' three
# ovals (tight 10 m / 4.5 m, long 22 m / 8 m, narrow 2.4 m), clean and with the paper's faults on
# one, two and three sensors for 10 s, with the brake (grids tight, long, narrow) and the stop
# (stop_<grid>, variant "stop"). Rule: if the brake takes any drive off the track that the stop
# keeps on, the default goes back to "stop".
#   ebnn-drake campaign --spec docs/results/grip_brake/other_ovals.yaml --out runs/campaigns/grip_brake_ovals
name: grip_brake_ovals
learner_sets:
  - {name: s0, group: shipped_cpu, models: shipped/cpu}
  - {name: s1, group: shipped_cpu, models: shipped/cpu_s1}
  - {name: s2, group: shipped_cpu, models: shipped/cpu_s2}
drives:
  - name: tight
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: stop_tight
    variant: stop
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: stop}}]
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: long
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    config: {track: {straight_length_m: 22.0, radius_m: 8.0}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: stop_long
    variant: stop
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: stop}}]
    config: {track: {straight_length_m: 22.0, radius_m: 8.0}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: narrow
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    config: {track: {width_m: 2.4}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: stop_narrow
    variant: stop
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: stop}}]
    config: {track: {width_m: 2.4}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
