# A fourth set of what no method was chosen on, fixed after MonitorConfig.gps_check_fix_yaw
# and SelectorConfig.departure_counts_as_distrust (chosen on fault_matrix_unseen2 and
# fault_matrix_unseen3) and before any drive of it: drive seeds 41 and 42, an oval none of
# the other grids drives (10 m straights, 8 m radius, 2.3 m wide: near the narrow end of the
# learners' training range), the faults from 4 s to 12 s at p = 1 and p = 0.4, severities
# between the matrix's default and mild ends other than the other unseen sets', and six other
# combinations. Today's defaults. Nothing is tuned on it.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen4/spec.yaml --out runs/campaigns/fault_matrix_unseen4
name: fault_matrix_unseen4
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [41, 42]
    config:
      track: {straight_length_m: 10.0, radius_m: 8.0, width_m: 2.3}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 1.5, drift_rate_mps: 0.12,
            noise_position_std_m: 0.25, noise_yaw_std_rad: 0.08}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 9, overexposure_gain: 2.2, noise_std: 25.0}
    scenarios:
      - stretch:gps=jump@1/4-12
      - stretch:gps=freeze@1/4-12
      - stretch:gps=dropout@1/4-12
      - stretch:gps=drift@1/4-12
      - stretch:gps=noise@1/4-12
      - stretch:left=bars@1/4-12
      - stretch:left=blackout@1/4-12
      - stretch:left=frozen@1/4-12
      - stretch:left=blur@1/4-12
      - stretch:left=overexposure@1/4-12
      - stretch:left=noise@1/4-12
      - stretch:right=bars@1/4-12
      - stretch:right=blackout@1/4-12
      - stretch:right=frozen@1/4-12
      - stretch:right=blur@1/4-12
      - stretch:right=overexposure@1/4-12
      - stretch:right=noise@1/4-12
      - stretch:gps=freeze,left=noise@1/4-12
      - stretch:gps=noise,right=overexposure@1/4-12
      - stretch:left=blur,right=frozen@1/4-12
      - stretch:gps=jump,left=frozen,right=noise@1/4-12
      - stretch:gps=noise,left=bars,right=frozen@1/4-12
      - stretch:gps=drift,left=blackout,right=overexposure@1/4-12
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [41, 42]
    config:
      track: {straight_length_m: 10.0, radius_m: 8.0, width_m: 2.3}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 1.5, drift_rate_mps: 0.12,
            noise_position_std_m: 0.25, noise_yaw_std_rad: 0.08}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 9, overexposure_gain: 2.2, noise_std: 25.0}
    scenarios:
      - stretch:gps=jump@0.4/4-12
      - stretch:gps=freeze@0.4/4-12
      - stretch:gps=dropout@0.4/4-12
      - stretch:gps=drift@0.4/4-12
      - stretch:gps=noise@0.4/4-12
      - stretch:left=bars@0.4/4-12
      - stretch:left=blackout@0.4/4-12
      - stretch:left=frozen@0.4/4-12
      - stretch:left=blur@0.4/4-12
      - stretch:left=overexposure@0.4/4-12
      - stretch:left=noise@0.4/4-12
      - stretch:right=bars@0.4/4-12
      - stretch:right=blackout@0.4/4-12
      - stretch:right=frozen@0.4/4-12
      - stretch:right=blur@0.4/4-12
      - stretch:right=overexposure@0.4/4-12
      - stretch:right=noise@0.4/4-12
      - stretch:gps=freeze,left=noise@0.4/4-12
      - stretch:gps=noise,right=overexposure@0.4/4-12
      - stretch:left=blur,right=frozen@0.4/4-12
      - stretch:gps=jump,left=frozen,right=noise@0.4/4-12
      - stretch:gps=noise,left=bars,right=frozen@0.4/4-12
      - stretch:gps=drift,left=blackout,right=overexposure@0.4/4-12
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [41, 42]
    config:
      track: {straight_length_m: 10.0, radius_m: 8.0, width_m: 2.3}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 1.5, drift_rate_mps: 0.12,
            noise_position_std_m: 0.25, noise_yaw_std_rad: 0.08}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 9, overexposure_gain: 2.2, noise_std: 25.0}
    laps: 3
    scenarios: [clean]
