# The fault matrix's conditions with all three sensors faulted at once, with drive seeds 1 and
# 2 (docs/results/fault_matrix_defaults has drive seed 0 only; the freeze triple at p = 0.7
# is in docs/results/fault_matrix_gps_repeat's more_seeds grid): today's default selector.
#   ebnn-drake campaign --spec docs/results/fault_matrix_more_seeds/spec.yaml --out runs/campaigns/fault_matrix_more_seeds
name: fault_matrix_more_seeds
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
  - name: all_three
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [1, 2]
    replay: false
    laps: 3
    scenarios:
      - stretch:gps=jump,left=bars,right=bars@1
      - stretch:gps=jump,left=bars,right=bars@0.7
      - stretch:gps=freeze,left=blackout,right=blackout@1
