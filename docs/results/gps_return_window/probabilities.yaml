# The return rule at fault probabilities the fault matrix does not use (it has p = 0.7 and 1):
# every GPS fault type at p = 0.3, 0.5 and 0.9, drive seeds 0-2, the default selector with the
# rule and without it (gps_return_checks_window false). Nothing was chosen or tuned on these:
# they ask whether the rule, found on the p = 0.7 drift, holds where the stream returns more
# or less often. Fixed before any of these drives ran.
#   ebnn-drake campaign --spec docs/results/gps_return_window/probabilities.yaml --out runs/campaigns/gps_return_probabilities
name: gps_return_probabilities
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - &grid
    name: p0.3
    selectors:
      - {density_gate: true, monitors: {enabled: true}}
      - {density_gate: true, monitors: {enabled: true, gps_return_checks_window: false}}
    replay: false
    seeds: [0, 1, 2]
    scenarios:
      - stretch:gps=jump@0.3
      - stretch:gps=freeze@0.3
      - stretch:gps=dropout@0.3
      - stretch:gps=drift@0.3
      - stretch:gps=noise@0.3
  - <<: *grid
    name: p0.5
    scenarios:
      - stretch:gps=jump@0.5
      - stretch:gps=freeze@0.5
      - stretch:gps=dropout@0.5
      - stretch:gps=drift@0.5
      - stretch:gps=noise@0.5
  - <<: *grid
    name: p0.9
    scenarios:
      - stretch:gps=jump@0.9
      - stretch:gps=freeze@0.9
      - stretch:gps=dropout@0.9
      - stretch:gps=drift@0.9
      - stretch:gps=noise@0.9
