# docs/results/fault_matrix_unseen's grids again, with the two rules its first run led to
# (MonitorConfig.frame_stale_until_change, SelectorConfig.fail_safe_trust_s = 0.5 s, both
# default since): these grids are no longer held out for them. Fixed before any drive ran.
# (A first try of the stop rule, 0.5 s of trust in a row, ran these grids as
# fault_matrix_unseen_fixed: its report is release_dwell/.)
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen/spec_trust.yaml --out runs/campaigns/fault_matrix_unseen_trust
# Issue #9's criteria on what no method was chosen on: drive seeds 7 and 8 (the matrix uses
# 0-2), an oval none of the matrix drives (12 m straights, 5.5 m radius, 2.8 m wide: inside
# the default learners' training range, cpu_ovals), the faults from 8 s to 20 s (the matrix:
# 15-25 s), at p = 1 and p = 0.5 (the matrix: 1 and 0.7), at severities between the matrix's
# default and mild ends, and sensor combinations the matrix does not drive. Today's default
# selector (density gate, monitors, fail-safe, departure monitor). Fixed before any drive ran;
# nothing is tuned on it.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen/spec.yaml --out runs/campaigns/fault_matrix_unseen
name: fault_matrix_unseen_trust
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [7, 8]
    config:
      track: {straight_length_m: 12.0, radius_m: 5.5, width_m: 2.8}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 3.0, drift_rate_mps: 0.1,
            noise_position_std_m: 0.5, noise_yaw_std_rad: 0.15}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 2.0, noise_std: 20.0}
    scenarios:
      - stretch:gps=jump@1/8-20
      - stretch:gps=freeze@1/8-20
      - stretch:gps=dropout@1/8-20
      - stretch:gps=drift@1/8-20
      - stretch:gps=noise@1/8-20
      - stretch:left=bars@1/8-20
      - stretch:left=blackout@1/8-20
      - stretch:left=frozen@1/8-20
      - stretch:left=blur@1/8-20
      - stretch:left=overexposure@1/8-20
      - stretch:left=noise@1/8-20
      - stretch:right=bars@1/8-20
      - stretch:right=blackout@1/8-20
      - stretch:right=frozen@1/8-20
      - stretch:right=blur@1/8-20
      - stretch:right=overexposure@1/8-20
      - stretch:right=noise@1/8-20
      - stretch:gps=noise,left=overexposure@1/8-20
      - stretch:gps=drift,right=noise@1/8-20
      - stretch:left=blur,right=frozen@1/8-20
      - stretch:gps=dropout,left=noise,right=overexposure@1/8-20
      - stretch:gps=jump,left=frozen,right=blur@1/8-20
      - stretch:gps=freeze,left=overexposure,right=noise@1/8-20
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [7, 8]
    config:
      track: {straight_length_m: 12.0, radius_m: 5.5, width_m: 2.8}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 3.0, drift_rate_mps: 0.1,
            noise_position_std_m: 0.5, noise_yaw_std_rad: 0.15}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 2.0, noise_std: 20.0}
    scenarios:
      - stretch:gps=jump@0.5/8-20
      - stretch:gps=freeze@0.5/8-20
      - stretch:gps=dropout@0.5/8-20
      - stretch:gps=drift@0.5/8-20
      - stretch:gps=noise@0.5/8-20
      - stretch:left=bars@0.5/8-20
      - stretch:left=blackout@0.5/8-20
      - stretch:left=frozen@0.5/8-20
      - stretch:left=blur@0.5/8-20
      - stretch:left=overexposure@0.5/8-20
      - stretch:left=noise@0.5/8-20
      - stretch:right=bars@0.5/8-20
      - stretch:right=blackout@0.5/8-20
      - stretch:right=frozen@0.5/8-20
      - stretch:right=blur@0.5/8-20
      - stretch:right=overexposure@0.5/8-20
      - stretch:right=noise@0.5/8-20
      - stretch:gps=noise,left=overexposure@0.5/8-20
      - stretch:gps=drift,right=noise@0.5/8-20
      - stretch:left=blur,right=frozen@0.5/8-20
      - stretch:gps=dropout,left=noise,right=overexposure@0.5/8-20
      - stretch:gps=jump,left=frozen,right=blur@0.5/8-20
      - stretch:gps=freeze,left=overexposure,right=noise@0.5/8-20
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [7, 8]
    config:
      track: {straight_length_m: 12.0, radius_m: 5.5, width_m: 2.8}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 3.0, drift_rate_mps: 0.1,
            noise_position_std_m: 0.5, noise_yaw_std_rad: 0.15}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 2.0, noise_std: 20.0}
    laps: 3
    scenarios: [clean]
