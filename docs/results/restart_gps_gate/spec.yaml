# Driving on after a fail-safe stop, with the GPS learner's density gated (density_gate_gps:
# true, the rule before) or not while the GPS monitor checks its fixes (false). Why: in the
# one drive of the fault matrix that left the track (drive seed 1, GPS freeze and both
# cameras blacked out at p = 0.7, training seed 2), after the restart the GPS net's density
# rose to 1.2-2 on fixes the monitor passed (the car accelerating off the line), the gate
# passed it over though its variance was the least, and the camera nets drove the car off.
# Of the 378 logged drives under today's defaults (every fault_matrix_* campaign, the paper
# schedule) that drive and its ablation twin are the only ones where the GPS density flagged
# a fix the monitor passed, so on every other one the two settings drive tick for tick the
# same. Fixed before this ran.
#   stop: the six onsets of docs/results/fail_safe_stop (all three sensors with their paper
#     fault at p = 1 for 10 s, then clean; 2 laps), the three shipped training seeds, drive
#     seeds 0-2, both settings: min_variance0 is the rule before, min_variance1 the new.
#   all_three: both all-three conditions at p = 0.7 of the fault matrix with the new setting,
#     drive seeds 1-3 (1-2 were driven with the rule before in fault_matrix_gps_repeat and
#     fault_matrix_more_seeds).
#   ebnn-drake campaign --spec docs/results/restart_gps_gate/spec.yaml --out runs/campaigns/restart_gps_gate
name: restart_gps_gate
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
  - name: stop
    scenarios: [docs/results/fail_safe_stop/stop_at_11_0s.yaml,
                docs/results/fail_safe_stop/stop_at_11_5s.yaml,
                docs/results/fail_safe_stop/stop_at_12_0s.yaml,
                docs/results/fail_safe_stop/stop_at_13_5s.yaml,
                docs/results/fail_safe_stop/stop_at_15_0s.yaml,
                docs/results/fail_safe_stop/stop_at_15_5s.yaml]
    selectors: [{density_gate: true, density_gate_gps: true, monitors: {enabled: true}},
                {density_gate: true, density_gate_gps: false, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    laps: 2
    replay: false
  - name: all_three
    scenarios:
      - stretch:gps=jump,left=bars,right=bars@0.7
      - stretch:gps=freeze,left=blackout,right=blackout@0.7
    selectors: [{density_gate: true, density_gate_gps: false, monitors: {enabled: true}}]
    seeds: [1, 2, 3]
    replay: false
