# Issue #9's fault matrix (every fault type on each sensor, pairs and all three, constant and
# at p = 0.7, clean, the mild severities: the scenarios of docs/results/fault_matrix_defaults)
# with the learners trained on many ovals (the many_ovals campaign's set, shipped as
# cpu_ovals), today's default selector, drive seed 0; on the default oval, and the constant
# faults and clean laps on the tight oval (10 m straights, 4.5 m radius), which the learners
# never drove. Settings fixed before it ran.
#   ebnn-drake campaign --spec docs/results/many_ovals/fault_matrix.yaml --out runs/campaigns/many_ovals_fault_matrix
name: many_ovals_fault_matrix
learner_sets:
  - {name: ovals, models: shipped/cpu_ovals}
drives:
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
  - name: tight_constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    seeds: [0]
    replay: false
    scenarios: [clean, "stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1", "stretch:left=bars@1", "stretch:left=blackout@1", "stretch:left=frozen@1", "stretch:left=blur@1", "stretch:left=overexposure@1", "stretch:left=noise@1", "stretch:right=bars@1", "stretch:right=blackout@1", "stretch:right=frozen@1", "stretch:right=blur@1", "stretch:right=overexposure@1", "stretch:right=noise@1", "stretch:gps=jump,left=bars@1", "stretch:gps=jump,right=bars@1", "stretch:left=bars,right=bars@1", "stretch:gps=jump,left=bars,right=bars@1", "stretch:gps=freeze,left=blackout@1", "stretch:gps=freeze,right=blackout@1", "stretch:left=blackout,right=blackout@1", "stretch:gps=freeze,left=blackout,right=blackout@1"]
