# The more_seeds grid of fault_matrix_gps_repeat with the repeated-fix rule off (its ablation
# on drive seeds 1 and 2; the rest of the ablation is fault_matrix_gps_velocity, seed 0).
#   ebnn-drake campaign --spec docs/results/fault_matrix_gps_repeat/repeat_off_more_seeds/spec.yaml --out runs/campaigns/fault_matrix_gps_repeat_off_more_seeds
name: fault_matrix_gps_repeat_off_more_seeds
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
  - name: more_seeds
    selectors: [{density_gate: true, monitors: {enabled: true, gps_flag_repeated_fix: false}}]
    seeds: [1, 2]
    replay: false
    laps: 3
    scenarios:
      - stretch:gps=freeze,left=blackout,right=blackout@0.7
