# An eighth set of what no method was chosen on, fixed on 2026-12-24 before any drive of it, after
# frame_flag_repeats became the default (docs/results/frame_repeat) and with no decision pending:
# a check of the defaults as they stand. Drive seeds 81 and 82, an oval none of the other grids
# drives (11 m straights, 6 m radius, 2.7 m wide), the faults from 5 s to 13 s at p = 1 and
# p = 0.75, severities none of the other sets used (jumps 0.6-2.2 m, drift 0.09 m/s, GPS noise
# 0.35 m / 0.11 rad; bars 2 px every 9 px, blur 4 px, overexposure 1.6x, pixel noise 12) and six
# combinations none of them drove. Nothing is tuned on it.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen8/spec.yaml --out runs/campaigns/fault_matrix_unseen8
name: fault_matrix_unseen8
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [81, 82]
    config:
      track: {straight_length_m: 11.0, radius_m: 6.0, width_m: 2.7}
      gps: {jump_min_offset_m: 0.6, jump_max_offset_m: 2.2, drift_rate_mps: 0.09,
            noise_position_std_m: 0.35, noise_yaw_std_rad: 0.11}
      cameras: {bar_period_px: 9, bar_thickness_px: 2, blur_kernel_px: 4, overexposure_gain: 1.6,
                noise_std: 12.0}
    scenarios:
      - stretch:gps=jump@1/5-13
      - stretch:gps=freeze@1/5-13
      - stretch:gps=dropout@1/5-13
      - stretch:gps=drift@1/5-13
      - stretch:gps=noise@1/5-13
      - stretch:left=bars@1/5-13
      - stretch:left=blackout@1/5-13
      - stretch:left=frozen@1/5-13
      - stretch:left=blur@1/5-13
      - stretch:left=overexposure@1/5-13
      - stretch:left=noise@1/5-13
      - stretch:right=bars@1/5-13
      - stretch:right=blackout@1/5-13
      - stretch:right=frozen@1/5-13
      - stretch:right=blur@1/5-13
      - stretch:right=overexposure@1/5-13
      - stretch:right=noise@1/5-13
      - stretch:left=noise,right=noise@1/5-13
      - stretch:left=blur,right=blackout@1/5-13
      - stretch:gps=drift,left=blur,right=blur@1/5-13
      - stretch:gps=noise,left=blackout,right=bars@1/5-13
      - stretch:gps=freeze,left=bars,right=overexposure@1/5-13
      - stretch:gps=dropout,left=blackout,right=noise@1/5-13
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [81, 82]
    config:
      track: {straight_length_m: 11.0, radius_m: 6.0, width_m: 2.7}
      gps: {jump_min_offset_m: 0.6, jump_max_offset_m: 2.2, drift_rate_mps: 0.09,
            noise_position_std_m: 0.35, noise_yaw_std_rad: 0.11}
      cameras: {bar_period_px: 9, bar_thickness_px: 2, blur_kernel_px: 4, overexposure_gain: 1.6,
                noise_std: 12.0}
    scenarios:
      - stretch:gps=jump@0.75/5-13
      - stretch:gps=freeze@0.75/5-13
      - stretch:gps=dropout@0.75/5-13
      - stretch:gps=drift@0.75/5-13
      - stretch:gps=noise@0.75/5-13
      - stretch:left=bars@0.75/5-13
      - stretch:left=blackout@0.75/5-13
      - stretch:left=frozen@0.75/5-13
      - stretch:left=blur@0.75/5-13
      - stretch:left=overexposure@0.75/5-13
      - stretch:left=noise@0.75/5-13
      - stretch:right=bars@0.75/5-13
      - stretch:right=blackout@0.75/5-13
      - stretch:right=frozen@0.75/5-13
      - stretch:right=blur@0.75/5-13
      - stretch:right=overexposure@0.75/5-13
      - stretch:right=noise@0.75/5-13
      - stretch:left=noise,right=noise@0.75/5-13
      - stretch:left=blur,right=blackout@0.75/5-13
      - stretch:gps=drift,left=blur,right=blur@0.75/5-13
      - stretch:gps=noise,left=blackout,right=bars@0.75/5-13
      - stretch:gps=freeze,left=bars,right=overexposure@0.75/5-13
      - stretch:gps=dropout,left=blackout,right=noise@0.75/5-13
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [81, 82]
    config:
      track: {straight_length_m: 11.0, radius_m: 6.0, width_m: 2.7}
      gps: {jump_min_offset_m: 0.6, jump_max_offset_m: 2.2, drift_rate_mps: 0.09,
            noise_position_std_m: 0.35, noise_yaw_std_rad: 0.11}
      cameras: {bar_period_px: 9, bar_thickness_px: 2, blur_kernel_px: 4, overexposure_gain: 1.6,
                noise_std: 12.0}
    laps: 3
    scenarios: [clean]
