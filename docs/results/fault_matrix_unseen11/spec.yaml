# An eleventh set of what no method was chosen on, fixed on 2026-12-25 before any drive of it,
# with the GPS monitor's ramp test the default and gps_return_nearer decided on unseen10
# (docs/results/gps_ramp), no decision pending: a check of the defaults as they stand. Drive
# seeds 111 and 112, an oval none of the other grids drives (9 m straights, 7.2 m radius, 3.4 m
# wide), the faults from 6 s to 15 s at p = 1 and p = 0.6, severities none of the other sets used
# (jumps 0.35-1.8 m, drift 0.06 m/s, GPS noise 0.2 m / 0.07 rad; bars 2 px every 6 px, blur 6 px,
# overexposure 2.2x, pixel noise 25) and five combinations none of them drove (and one camera
# pair). Nothing is tuned on it.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen11/spec.yaml --out runs/campaigns/fault_matrix_unseen11
name: fault_matrix_unseen11
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [111, 112]
    config:
      track: {straight_length_m: 9.0, radius_m: 7.2, width_m: 3.4}
      gps: {jump_min_offset_m: 0.35, jump_max_offset_m: 1.8, drift_rate_mps: 0.06,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.07}
      cameras: {bar_period_px: 6, bar_thickness_px: 2, blur_kernel_px: 6, overexposure_gain: 2.2,
                noise_std: 25.0}
    scenarios:
      - stretch:gps=jump@1/6-15
      - stretch:gps=freeze@1/6-15
      - stretch:gps=dropout@1/6-15
      - stretch:gps=drift@1/6-15
      - stretch:gps=noise@1/6-15
      - stretch:left=bars@1/6-15
      - stretch:left=blackout@1/6-15
      - stretch:left=frozen@1/6-15
      - stretch:left=blur@1/6-15
      - stretch:left=overexposure@1/6-15
      - stretch:left=noise@1/6-15
      - stretch:right=bars@1/6-15
      - stretch:right=blackout@1/6-15
      - stretch:right=frozen@1/6-15
      - stretch:right=blur@1/6-15
      - stretch:right=overexposure@1/6-15
      - stretch:right=noise@1/6-15
      - stretch:left=bars,right=blur@1/6-15
      - stretch:gps=jump,right=blackout@1/6-15
      - stretch:gps=freeze,left=noise,right=blur@1/6-15
      - stretch:gps=noise,left=frozen,right=overexposure@1/6-15
      - stretch:gps=dropout,left=bars,right=bars@1/6-15
      - stretch:gps=drift,left=noise,right=overexposure@1/6-15
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [111, 112]
    config:
      track: {straight_length_m: 9.0, radius_m: 7.2, width_m: 3.4}
      gps: {jump_min_offset_m: 0.35, jump_max_offset_m: 1.8, drift_rate_mps: 0.06,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.07}
      cameras: {bar_period_px: 6, bar_thickness_px: 2, blur_kernel_px: 6, overexposure_gain: 2.2,
                noise_std: 25.0}
    scenarios:
      - stretch:gps=jump@0.6/6-15
      - stretch:gps=freeze@0.6/6-15
      - stretch:gps=dropout@0.6/6-15
      - stretch:gps=drift@0.6/6-15
      - stretch:gps=noise@0.6/6-15
      - stretch:left=bars@0.6/6-15
      - stretch:left=blackout@0.6/6-15
      - stretch:left=frozen@0.6/6-15
      - stretch:left=blur@0.6/6-15
      - stretch:left=overexposure@0.6/6-15
      - stretch:left=noise@0.6/6-15
      - stretch:right=bars@0.6/6-15
      - stretch:right=blackout@0.6/6-15
      - stretch:right=frozen@0.6/6-15
      - stretch:right=blur@0.6/6-15
      - stretch:right=overexposure@0.6/6-15
      - stretch:right=noise@0.6/6-15
      - stretch:left=bars,right=blur@0.6/6-15
      - stretch:gps=jump,right=blackout@0.6/6-15
      - stretch:gps=freeze,left=noise,right=blur@0.6/6-15
      - stretch:gps=noise,left=frozen,right=overexposure@0.6/6-15
      - stretch:gps=dropout,left=bars,right=bars@0.6/6-15
      - stretch:gps=drift,left=noise,right=overexposure@0.6/6-15
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [111, 112]
    config:
      track: {straight_length_m: 9.0, radius_m: 7.2, width_m: 3.4}
      gps: {jump_min_offset_m: 0.35, jump_max_offset_m: 1.8, drift_rate_mps: 0.06,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.07}
      cameras: {bar_period_px: 6, bar_thickness_px: 2, blur_kernel_px: 6, overexposure_gain: 2.2,
                noise_std: 25.0}
    laps: 3
    scenarios: [clean]
