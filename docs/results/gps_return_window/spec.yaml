# The GPS monitor's return judged also against the passed fixes still in the window
# (MonitorConfig.gps_return_checks_window, on by default since this campaign), on the one
# fault-matrix condition whose flags it changes: replayed on the logged fixes of the 204
# cross_check drives, every other GPS condition and every clean drive keeps its flags tick for
# tick (so those drives are the same with it). The intermittent GPS drift (p = 0.7, a
# development fault) with drive seeds 0-9, the default selector with the rule and without it,
# and the cross-check at 3 sigmas with it. Fixed before any of these drives ran.
#   ebnn-drake campaign --spec docs/results/gps_return_window/spec.yaml --out runs/campaigns/gps_return_window
name: gps_return_window
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: intermittent
    selectors:
      - {density_gate: true, monitors: {enabled: true}}
      - {density_gate: true, monitors: {enabled: true, gps_return_checks_window: false}}
      - {density_gate: true, monitors: {enabled: true}, cross_check_sigmas: 3.0}
    replay: false
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
    scenarios:
      - stretch:gps=drift@0.7
