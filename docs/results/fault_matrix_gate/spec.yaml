# The fault matrix (ebnn_drake/campaigns/fault_matrix.yaml: every fault type on each sensor,
# the pairs and all three, constant and intermittent, the mild severities) on the three
# shipped training seeds (trained on standing starts, docs/results/paper_launches), each with
# the ensemble as it would ship if the defaults switched: min variance, calibrated fail-safe,
# fail-safe steering along the track, the feature-density gate and the sensor monitors.
# One drive seed per training seed: the spread is over training seeds. And the paper
# schedule with the same selector (Table I with it). Settings fixed
# before measuring; the development / held-out split and the materiality thresholds are
# fault_matrix.yaml's (docs/design.md §7).
#   ebnn-drake campaign --spec docs/results/fault_matrix_gate/spec.yaml --out runs/campaigns/fault_matrix_gate
name: fault_matrix_gate
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
  # Table I with the gate and monitors (the same learners without them: paper_launches).
  - name: paper
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    scenarios: [paper]
    seeds: [0]
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0]
    replay: false
    scenarios:
      - stretch:gps=jump@1
      - stretch:gps=freeze@1
      - stretch:gps=dropout@1
      - stretch:gps=drift@1
      - stretch:gps=noise@1
      - stretch:left=bars@1
      - stretch:left=blackout@1
      - stretch:left=frozen@1
      - stretch:left=blur@1
      - stretch:left=overexposure@1
      - stretch:left=noise@1
      - stretch:right=bars@1
      - stretch:right=blackout@1
      - stretch:right=frozen@1
      - stretch:right=blur@1
      - stretch:right=overexposure@1
      - stretch:right=noise@1
      - stretch:gps=jump,left=bars@1
      - stretch:gps=jump,right=bars@1
      - stretch:left=bars,right=bars@1
      - stretch:gps=jump,left=bars,right=bars@1
      - stretch:gps=freeze,left=blackout@1
      - stretch:gps=freeze,right=blackout@1
      - stretch:left=blackout,right=blackout@1
      - stretch:gps=freeze,left=blackout,right=blackout@1
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0]
    replay: false
    scenarios:
      - stretch:gps=jump@0.7
      - stretch:gps=freeze@0.7
      - stretch:gps=dropout@0.7
      - stretch:gps=drift@0.7
      - stretch:gps=noise@0.7
      - stretch:left=bars@0.7
      - stretch:left=blackout@0.7
      - stretch:left=frozen@0.7
      - stretch:left=blur@0.7
      - stretch:left=overexposure@0.7
      - stretch:left=noise@0.7
      - stretch:right=bars@0.7
      - stretch:right=blackout@0.7
      - stretch:right=frozen@0.7
      - stretch:right=blur@0.7
      - stretch:right=overexposure@0.7
      - stretch:right=noise@0.7
      - stretch:gps=jump,left=bars@0.7
      - stretch:gps=jump,right=bars@0.7
      - stretch:left=bars,right=bars@0.7
      - stretch:gps=jump,left=bars,right=bars@0.7
      - stretch:gps=freeze,left=blackout@0.7
      - stretch:gps=freeze,right=blackout@0.7
      - stretch:left=blackout,right=blackout@0.7
      - stretch:gps=freeze,left=blackout,right=blackout@0.7
  # No clean run may engage the fail-safe.
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0]
    replay: false
    laps: 3
    scenarios: [clean]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0]
    replay: false
    config:
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
      cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
    scenarios:
      - stretch:gps=jump@1
      - stretch:gps=freeze@1
      - stretch:gps=dropout@1
      - stretch:gps=drift@1
      - stretch:gps=noise@1
      - stretch:left=bars@1
      - stretch:left=blackout@1
      - stretch:left=frozen@1
      - stretch:left=blur@1
      - stretch:left=overexposure@1
      - stretch:left=noise@1
      - stretch:right=bars@1
      - stretch:right=blackout@1
      - stretch:right=frozen@1
      - stretch:right=blur@1
      - stretch:right=overexposure@1
      - stretch:right=noise@1
