# The GPS monitor's newest fix against the mean of the window's others, at its own limit
# (MonitorConfig.gps_max_newest_shift_m = 3 cm, from clean fixes alone), on the fault-matrix
# conditions whose flags it changes: replayed on the logged fixes of the 204 default-selector
# drives of fault_matrix_ovals, only the GPS drift's flags change (constant, intermittent and
# mild); every other condition and every clean drive keeps its flags tick for tick (so those
# drives are the same with it). The drift (a development fault) at p = 0.7 and 1, and the
# mild drift (0.05 m/s, held out: reported, not chosen on), drive seeds 0-9, the default
# selector with the check and without it (0). Fixed before any of these drives ran.
#   ebnn-drake campaign --spec docs/results/gps_newest_shift/spec.yaml --out runs/campaigns/gps_newest_shift
name: gps_newest_shift
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - &grid
    name: drift
    selectors:
      - {density_gate: true, monitors: {enabled: true}}
      - {density_gate: true, monitors: {enabled: true, gps_max_newest_shift_m: 0.0}}
    replay: false
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
    scenarios:
      - stretch:gps=drift@0.7
      - stretch:gps=drift@1
  - <<: *grid
    name: mild
    config:
      gps: {drift_rate_mps: 0.05}
    scenarios:
      - stretch:gps=drift@1
