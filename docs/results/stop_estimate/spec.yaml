# Ran as `stop_steering: estimate`, the name of the rule before it became what `track` does
# with the monitors on (the default since this README's verdict); `track` runs the same.
# SelectorConfig.stop_steering "estimate": the fail-safe stop steers along the track from the
# GPS monitor's estimate (the last fix it passed, dead-reckoned) instead of FailSafeSteering's
# own dead reckoning from the last fix the GPS learner was trusted on. Why: the one drive of
# docs/results/grip_brake/other_ovals.yaml that left the track (shipped/cpu on the long oval):
# the GPS net was never trusted there, so the stop had no estimate and held its steering into
# the turn. A first screen, fixed before any drive: the long and the tight oval of that spec
# (every drive there has the GPS net never trusted), against its brake grids (the same code
# but for this setting, f9bdfaa). Not a default: that needs the fault matrix, the paper
# schedule and held-out ovals with it.
#   ebnn-drake campaign --spec docs/results/stop_estimate/spec.yaml --out runs/campaigns/stop_estimate
name: stop_estimate
learner_sets:
  - {name: s0, group: shipped_cpu, models: shipped/cpu}
  - {name: s1, group: shipped_cpu, models: shipped/cpu_s1}
  - {name: s2, group: shipped_cpu, models: shipped/cpu_s2}
drives:
  - name: tight
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true, departure_grip_action: brake}}]
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: long
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true, departure_grip_action: brake}}]
    config: {track: {straight_length_m: 22.0, radius_m: 8.0}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
