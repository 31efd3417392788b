# A seventh set of what no method was chosen on, fixed on 2026-12-24 before any drive of it and
# before MonitorConfig.frame_flag_repeats was decided (docs/results/frame_repeat; it is held out
# for it): drive seeds 71 and 72, an oval none of the other grids drives (13 m straights, 7 m
# radius, 2.9 m wide), the faults from 4 s to 16 s at p = 1 and p = 0.9, severities none of the
# other sets used (jumps 1.5-4 m, drift 0.12 m/s, GPS noise 0.8 m / 0.25 rad; bars 1 px every
# 5 px, blur 11 px, overexposure 1.75x, pixel noise 15) and six combinations none of them drove.
# The defaults of the commit it runs at, and the same with frame_flag_repeats (grids repeat_*).
# Nothing is tuned on it.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen7/spec.yaml --out runs/campaigns/fault_matrix_unseen7
name: fault_matrix_unseen7
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [71, 72]
    config:
      track: {straight_length_m: 13.0, radius_m: 7.0, width_m: 2.9}
      gps: {jump_min_offset_m: 1.5, jump_max_offset_m: 4.0, drift_rate_mps: 0.12,
            noise_position_std_m: 0.8, noise_yaw_std_rad: 0.25}
      cameras: {bar_period_px: 5, bar_thickness_px: 1, blur_kernel_px: 11, overexposure_gain: 1.75,
                noise_std: 15.0}
    scenarios:
      - stretch:gps=jump@1/4-16
      - stretch:gps=freeze@1/4-16
      - stretch:gps=dropout@1/4-16
      - stretch:gps=drift@1/4-16
      - stretch:gps=noise@1/4-16
      - stretch:left=bars@1/4-16
      - stretch:left=blackout@1/4-16
      - stretch:left=frozen@1/4-16
      - stretch:left=blur@1/4-16
      - stretch:left=overexposure@1/4-16
      - stretch:left=noise@1/4-16
      - stretch:right=bars@1/4-16
      - stretch:right=blackout@1/4-16
      - stretch:right=frozen@1/4-16
      - stretch:right=blur@1/4-16
      - stretch:right=overexposure@1/4-16
      - stretch:right=noise@1/4-16
      - stretch:gps=freeze,right=frozen@1/4-16
      - stretch:left=frozen,right=overexposure@1/4-16
      - stretch:gps=jump,left=frozen,right=frozen@1/4-16
      - stretch:gps=drift,left=blackout,right=frozen@1/4-16
      - stretch:gps=dropout,left=bars,right=blur@1/4-16
      - stretch:gps=jump,left=overexposure,right=blackout@1/4-16
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [71, 72]
    config:
      track: {straight_length_m: 13.0, radius_m: 7.0, width_m: 2.9}
      gps: {jump_min_offset_m: 1.5, jump_max_offset_m: 4.0, drift_rate_mps: 0.12,
            noise_position_std_m: 0.8, noise_yaw_std_rad: 0.25}
      cameras: {bar_period_px: 5, bar_thickness_px: 1, blur_kernel_px: 11, overexposure_gain: 1.75,
                noise_std: 15.0}
    scenarios:
      - stretch:gps=jump@0.9/4-16
      - stretch:gps=freeze@0.9/4-16
      - stretch:gps=dropout@0.9/4-16
      - stretch:gps=drift@0.9/4-16
      - stretch:gps=noise@0.9/4-16
      - stretch:left=bars@0.9/4-16
      - stretch:left=blackout@0.9/4-16
      - stretch:left=frozen@0.9/4-16
      - stretch:left=blur@0.9/4-16
      - stretch:left=overexposure@0.9/4-16
      - stretch:left=noise@0.9/4-16
      - stretch:right=bars@0.9/4-16
      - stretch:right=blackout@0.9/4-16
      - stretch:right=frozen@0.9/4-16
      - stretch:right=blur@0.9/4-16
      - stretch:right=overexposure@0.9/4-16
      - stretch:right=noise@0.9/4-16
      - stretch:gps=freeze,right=frozen@0.9/4-16
      - stretch:left=frozen,right=overexposure@0.9/4-16
      - stretch:gps=jump,left=frozen,right=frozen@0.9/4-16
      - stretch:gps=drift,left=blackout,right=frozen@0.9/4-16
      - stretch:gps=dropout,left=bars,right=blur@0.9/4-16
      - stretch:gps=jump,left=overexposure,right=blackout@0.9/4-16
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [71, 72]
    config:
      track: {straight_length_m: 13.0, radius_m: 7.0, width_m: 2.9}
      gps: {jump_min_offset_m: 1.5, jump_max_offset_m: 4.0, drift_rate_mps: 0.12,
            noise_position_std_m: 0.8, noise_yaw_std_rad: 0.25}
      cameras: {bar_period_px: 5, bar_thickness_px: 1, blur_kernel_px: 11, overexposure_gain: 1.75,
                noise_std: 15.0}
    laps: 3
    scenarios: [clean]
  - name: repeat_constant
    variant: repeat
    selectors: [{density_gate: true, monitors: {enabled: true, frame_flag_repeats: true}}]
    seeds: [71, 72]
    config:
      track: {straight_length_m: 13.0, radius_m: 7.0, width_m: 2.9}
      gps: {jump_min_offset_m: 1.5, jump_max_offset_m: 4.0, drift_rate_mps: 0.12,
            noise_position_std_m: 0.8, noise_yaw_std_rad: 0.25}
      cameras: {bar_period_px: 5, bar_thickness_px: 1, blur_kernel_px: 11, overexposure_gain: 1.75,
                noise_std: 15.0}
    scenarios:
      - stretch:gps=jump@1/4-16
      - stretch:gps=freeze@1/4-16
      - stretch:gps=dropout@1/4-16
      - stretch:gps=drift@1/4-16
      - stretch:gps=noise@1/4-16
      - stretch:left=bars@1/4-16
      - stretch:left=blackout@1/4-16
      - stretch:left=frozen@1/4-16
      - stretch:left=blur@1/4-16
      - stretch:left=overexposure@1/4-16
      - stretch:left=noise@1/4-16
      - stretch:right=bars@1/4-16
      - stretch:right=blackout@1/4-16
      - stretch:right=frozen@1/4-16
      - stretch:right=blur@1/4-16
      - stretch:right=overexposure@1/4-16
      - stretch:right=noise@1/4-16
      - stretch:gps=freeze,right=frozen@1/4-16
      - stretch:left=frozen,right=overexposure@1/4-16
      - stretch:gps=jump,left=frozen,right=frozen@1/4-16
      - stretch:gps=drift,left=blackout,right=frozen@1/4-16
      - stretch:gps=dropout,left=bars,right=blur@1/4-16
      - stretch:gps=jump,left=overexposure,right=blackout@1/4-16
  - name: repeat_intermittent
    variant: repeat
    selectors: [{density_gate: true, monitors: {enabled: true, frame_flag_repeats: true}}]
    seeds: [71, 72]
    config:
      track: {straight_length_m: 13.0, radius_m: 7.0, width_m: 2.9}
      gps: {jump_min_offset_m: 1.5, jump_max_offset_m: 4.0, drift_rate_mps: 0.12,
            noise_position_std_m: 0.8, noise_yaw_std_rad: 0.25}
      cameras: {bar_period_px: 5, bar_thickness_px: 1, blur_kernel_px: 11, overexposure_gain: 1.75,
                noise_std: 15.0}
    scenarios:
      - stretch:gps=jump@0.9/4-16
      - stretch:gps=freeze@0.9/4-16
      - stretch:gps=dropout@0.9/4-16
      - stretch:gps=drift@0.9/4-16
      - stretch:gps=noise@0.9/4-16
      - stretch:left=bars@0.9/4-16
      - stretch:left=blackout@0.9/4-16
      - stretch:left=frozen@0.9/4-16
      - stretch:left=blur@0.9/4-16
      - stretch:left=overexposure@0.9/4-16
      - stretch:left=noise@0.9/4-16
      - stretch:right=bars@0.9/4-16
      - stretch:right=blackout@0.9/4-16
      - stretch:right=frozen@0.9/4-16
      - stretch:right=blur@0.9/4-16
      - stretch:right=overexposure@0.9/4-16
      - stretch:right=noise@0.9/4-16
      - stretch:gps=freeze,right=frozen@0.9/4-16
      - stretch:left=frozen,right=overexposure@0.9/4-16
      - stretch:gps=jump,left=frozen,right=frozen@0.9/4-16
      - stretch:gps=drift,left=blackout,right=frozen@0.9/4-16
      - stretch:gps=dropout,left=bars,right=blur@0.9/4-16
      - stretch:gps=jump,left=overexposure,right=blackout@0.9/4-16
  - name: repeat_clean
    variant: repeat
    selectors: [{density_gate: true, monitors: {enabled: true, frame_flag_repeats: true}}]
    seeds: [71, 72]
    config:
      track: {straight_length_m: 13.0, radius_m: 7.0, width_m: 2.9}
      gps: {jump_min_offset_m: 1.5, jump_max_offset_m: 4.0, drift_rate_mps: 0.12,
            noise_position_std_m: 0.8, noise_yaw_std_rad: 0.25}
      cameras: {bar_period_px: 5, bar_thickness_px: 1, blur_kernel_px: 11, overexposure_gain: 1.75,
                noise_std: 15.0}
    laps: 3
    scenarios: [clean]
