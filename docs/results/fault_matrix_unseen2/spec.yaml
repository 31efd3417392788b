# A second set of what no method was chosen on, fixed after the two rules that
# docs/results/fault_matrix_unseen led to and before any drive of it: drive seeds 21 and 22,
# an oval none of the matrix drives (18 m straights, 7.5 m radius, 2.4 m wide), the faults
# from 5 s to 15 s, at p = 1 and p = 0.3, severities between the matrix's default and mild
# ends other than fault_matrix_unseen's, and other sensor combinations. Today's defaults.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen2/spec.yaml --out runs/campaigns/fault_matrix_unseen2
name: fault_matrix_unseen2
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [21, 22]
    config:
      track: {straight_length_m: 18.0, radius_m: 7.5, width_m: 2.4}
      gps: {jump_min_offset_m: 2.0, jump_max_offset_m: 4.0, drift_rate_mps: 0.15,
            noise_position_std_m: 0.3, noise_yaw_std_rad: 0.1}
      cameras: {bar_thickness_px: 4, blur_kernel_px: 7, overexposure_gain: 2.5, noise_std: 30.0}
    scenarios:
      - stretch:gps=jump@1/5-15
      - stretch:gps=freeze@1/5-15
      - stretch:gps=dropout@1/5-15
      - stretch:gps=drift@1/5-15
      - stretch:gps=noise@1/5-15
      - stretch:left=bars@1/5-15
      - stretch:left=blackout@1/5-15
      - stretch:left=frozen@1/5-15
      - stretch:left=blur@1/5-15
      - stretch:left=overexposure@1/5-15
      - stretch:left=noise@1/5-15
      - stretch:right=bars@1/5-15
      - stretch:right=blackout@1/5-15
      - stretch:right=frozen@1/5-15
      - stretch:right=blur@1/5-15
      - stretch:right=overexposure@1/5-15
      - stretch:right=noise@1/5-15
      - stretch:gps=drift,left=frozen@1/5-15
      - stretch:gps=noise,right=frozen@1/5-15
      - stretch:left=overexposure,right=noise@1/5-15
      - stretch:gps=freeze,left=blur,right=overexposure@1/5-15
      - stretch:gps=noise,left=frozen,right=frozen@1/5-15
      - stretch:gps=drift,left=noise,right=blur@1/5-15
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [21, 22]
    config:
      track: {straight_length_m: 18.0, radius_m: 7.5, width_m: 2.4}
      gps: {jump_min_offset_m: 2.0, jump_max_offset_m: 4.0, drift_rate_mps: 0.15,
            noise_position_std_m: 0.3, noise_yaw_std_rad: 0.1}
      cameras: {bar_thickness_px: 4, blur_kernel_px: 7, overexposure_gain: 2.5, noise_std: 30.0}
    scenarios:
      - stretch:gps=jump@0.3/5-15
      - stretch:gps=freeze@0.3/5-15
      - stretch:gps=dropout@0.3/5-15
      - stretch:gps=drift@0.3/5-15
      - stretch:gps=noise@0.3/5-15
      - stretch:left=bars@0.3/5-15
      - stretch:left=blackout@0.3/5-15
      - stretch:left=frozen@0.3/5-15
      - stretch:left=blur@0.3/5-15
      - stretch:left=overexposure@0.3/5-15
      - stretch:left=noise@0.3/5-15
      - stretch:right=bars@0.3/5-15
      - stretch:right=blackout@0.3/5-15
      - stretch:right=frozen@0.3/5-15
      - stretch:right=blur@0.3/5-15
      - stretch:right=overexposure@0.3/5-15
      - stretch:right=noise@0.3/5-15
      - stretch:gps=drift,left=frozen@0.3/5-15
      - stretch:gps=noise,right=frozen@0.3/5-15
      - stretch:left=overexposure,right=noise@0.3/5-15
      - stretch:gps=freeze,left=blur,right=overexposure@0.3/5-15
      - stretch:gps=noise,left=frozen,right=frozen@0.3/5-15
      - stretch:gps=drift,left=noise,right=blur@0.3/5-15
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [21, 22]
    config:
      track: {straight_length_m: 18.0, radius_m: 7.5, width_m: 2.4}
      gps: {jump_min_offset_m: 2.0, jump_max_offset_m: 4.0, drift_rate_mps: 0.15,
            noise_position_std_m: 0.3, noise_yaw_std_rad: 0.1}
      cameras: {bar_thickness_px: 4, blur_kernel_px: 7, overexposure_gain: 2.5, noise_std: 30.0}
    laps: 3
    scenarios: [clean]
