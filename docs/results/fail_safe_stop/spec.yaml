# The fail-safe stop wherever it happens on the lap: all three sensors faulted at once (the
# paper's faults, p = 1, 10 s) at six onsets of lap 1 of the shipped ensemble (t = 11 s is
# ~5 m before the second turn's entry, 12 s at it, 13.5 s mid-turn, 15 s near its exit,
# 15.5 s just before the straight), the stop steered along the track from the dead-reckoned
# state (FailSafeSteering, the default) or holding the last steering command (the stop before
# it), with the density gate and the sensor monitors, 3 drive seeds. Settings fixed before measuring (docs/design.md §6).
#   ebnn-drake campaign --spec docs/results/fail_safe_stop/spec.yaml --out runs/campaigns/fail_safe_stop
name: fail_safe_stop
learner_sets:
  - {name: shipped, models: shipped/cpu_expert100}
drives:
  - name: stop
    scenarios: [docs/results/fail_safe_stop/stop_at_11_0s.yaml,
                docs/results/fail_safe_stop/stop_at_11_5s.yaml,
                docs/results/fail_safe_stop/stop_at_12_0s.yaml,
                docs/results/fail_safe_stop/stop_at_13_5s.yaml,
                docs/results/fail_safe_stop/stop_at_15_0s.yaml,
                docs/results/fail_safe_stop/stop_at_15_5s.yaml]
    # With the density gate and the monitors (off by default): without them the shipped
    # learners never stop here (a barred camera stays below its threshold; a first try of this
    # spec without them crashed 2.2 s after every onset, the fail-safe never engaged).
    selectors: [{stop_steering: track, density_gate: true, monitors: {enabled: true}},
                {stop_steering: hold, density_gate: true, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    laps: 2  # Lap 1 has the stop; lap 2 shows the restart.
    replay: false
