# A third set of what no method was chosen on, fixed after MonitorConfig.gps_check_fix_yaw
# (the rule fault_matrix_unseen2's crash led to) and before any drive of it: drive seeds 31
# and 32, an oval none of the other grids drives (22 m straights, 4.5 m radius: the tightest
# turns of the learners' training range, 3.2 m wide), the faults from 6 s to 16 s at p = 1
# and p = 0.5, severities between the matrix's default and mild ends other than the two
# unseen sets', and six other combinations. Today's defaults. Nothing is tuned on it.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen3/spec.yaml --out runs/campaigns/fault_matrix_unseen3
name: fault_matrix_unseen3
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [31, 32]
    config:
      track: {straight_length_m: 22.0, radius_m: 4.5, width_m: 3.2}
      gps: {jump_min_offset_m: 1.0, jump_max_offset_m: 2.5, drift_rate_mps: 0.08,
            noise_position_std_m: 0.4, noise_yaw_std_rad: 0.12}
      cameras: {bar_thickness_px: 3, blur_kernel_px: 5, overexposure_gain: 1.8, noise_std: 15.0}
    scenarios:
      - stretch:gps=jump@1/6-16
      - stretch:gps=freeze@1/6-16
      - stretch:gps=dropout@1/6-16
      - stretch:gps=drift@1/6-16
      - stretch:gps=noise@1/6-16
      - stretch:left=bars@1/6-16
      - stretch:left=blackout@1/6-16
      - stretch:left=frozen@1/6-16
      - stretch:left=blur@1/6-16
      - stretch:left=overexposure@1/6-16
      - stretch:left=noise@1/6-16
      - stretch:right=bars@1/6-16
      - stretch:right=blackout@1/6-16
      - stretch:right=frozen@1/6-16
      - stretch:right=blur@1/6-16
      - stretch:right=overexposure@1/6-16
      - stretch:right=noise@1/6-16
      - stretch:gps=noise,left=blur@1/6-16
      - stretch:gps=jump,right=frozen@1/6-16
      - stretch:left=frozen,right=bars@1/6-16
      - stretch:gps=dropout,left=overexposure,right=frozen@1/6-16
      - stretch:gps=noise,left=noise,right=blackout@1/6-16
      - stretch:gps=drift,left=bars,right=noise@1/6-16
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [31, 32]
    config:
      track: {straight_length_m: 22.0, radius_m: 4.5, width_m: 3.2}
      gps: {jump_min_offset_m: 1.0, jump_max_offset_m: 2.5, drift_rate_mps: 0.08,
            noise_position_std_m: 0.4, noise_yaw_std_rad: 0.12}
      cameras: {bar_thickness_px: 3, blur_kernel_px: 5, overexposure_gain: 1.8, noise_std: 15.0}
    scenarios:
      - stretch:gps=jump@0.5/6-16
      - stretch:gps=freeze@0.5/6-16
      - stretch:gps=dropout@0.5/6-16
      - stretch:gps=drift@0.5/6-16
      - stretch:gps=noise@0.5/6-16
      - stretch:left=bars@0.5/6-16
      - stretch:left=blackout@0.5/6-16
      - stretch:left=frozen@0.5/6-16
      - stretch:left=blur@0.5/6-16
      - stretch:left=overexposure@0.5/6-16
      - stretch:left=noise@0.5/6-16
      - stretch:right=bars@0.5/6-16
      - stretch:right=blackout@0.5/6-16
      - stretch:right=frozen@0.5/6-16
      - stretch:right=blur@0.5/6-16
      - stretch:right=overexposure@0.5/6-16
      - stretch:right=noise@0.5/6-16
      - stretch:gps=noise,left=blur@0.5/6-16
      - stretch:gps=jump,right=frozen@0.5/6-16
      - stretch:left=frozen,right=bars@0.5/6-16
      - stretch:gps=dropout,left=overexposure,right=frozen@0.5/6-16
      - stretch:gps=noise,left=noise,right=blackout@0.5/6-16
      - stretch:gps=drift,left=bars,right=noise@0.5/6-16
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [31, 32]
    config:
      track: {straight_length_m: 22.0, radius_m: 4.5, width_m: 3.2}
      gps: {jump_min_offset_m: 1.0, jump_max_offset_m: 2.5, drift_rate_mps: 0.08,
            noise_position_std_m: 0.4, noise_yaw_std_rad: 0.12}
      cameras: {bar_thickness_px: 3, blur_kernel_px: 5, overexposure_gain: 1.8, noise_std: 15.0}
    laps: 3
    scenarios: [clean]
