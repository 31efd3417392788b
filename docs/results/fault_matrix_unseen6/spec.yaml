# A sixth set of what no method was chosen on, fixed on 2026-12-24 before any drive of it and
# before MonitorConfig.frame_travel_min_speed_mps (docs/results/frame_standing) and
# SelectorConfig.stop_steering "estimate" (docs/results/stop_estimate) were decided: drive seeds
# 61 and 62, an oval none of the other grids drives (20 m straights, 6.5 m radius, 2.5 m wide),
# the faults from 6 s to 14 s at p = 1 and p = 0.8, severities none of the other sets used
# (jumps 0.5-3 m, drift 0.1 m/s, GPS noise 0.4 m / 0.12 rad; bars 2 px every 6 px, blur 5 px,
# overexposure 2x, pixel noise 20) and six combinations none of them drove. The defaults of the
# commit it runs at (its README names it). Nothing is tuned on it.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen6/spec.yaml --out runs/campaigns/fault_matrix_unseen6
name: fault_matrix_unseen6
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [61, 62]
    config:
      track: {straight_length_m: 20.0, radius_m: 6.5, width_m: 2.5}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 3.0, drift_rate_mps: 0.1,
            noise_position_std_m: 0.4, noise_yaw_std_rad: 0.12}
      cameras: {bar_period_px: 6, bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 2.0,
                noise_std: 20.0}
    scenarios:
      - stretch:gps=jump@1/6-14
      - stretch:gps=freeze@1/6-14
      - stretch:gps=dropout@1/6-14
      - stretch:gps=drift@1/6-14
      - stretch:gps=noise@1/6-14
      - stretch:left=bars@1/6-14
      - stretch:left=blackout@1/6-14
      - stretch:left=frozen@1/6-14
      - stretch:left=blur@1/6-14
      - stretch:left=overexposure@1/6-14
      - stretch:left=noise@1/6-14
      - stretch:right=bars@1/6-14
      - stretch:right=blackout@1/6-14
      - stretch:right=frozen@1/6-14
      - stretch:right=blur@1/6-14
      - stretch:right=overexposure@1/6-14
      - stretch:right=noise@1/6-14
      - stretch:gps=dropout,left=blur@1/6-14
      - stretch:left=noise,right=overexposure@1/6-14
      - stretch:gps=drift,left=overexposure,right=frozen@1/6-14
      - stretch:gps=jump,left=blackout,right=noise@1/6-14
      - stretch:gps=freeze,left=frozen,right=blur@1/6-14
      - stretch:gps=dropout,left=frozen,right=frozen@1/6-14
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [61, 62]
    config:
      track: {straight_length_m: 20.0, radius_m: 6.5, width_m: 2.5}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 3.0, drift_rate_mps: 0.1,
            noise_position_std_m: 0.4, noise_yaw_std_rad: 0.12}
      cameras: {bar_period_px: 6, bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 2.0,
                noise_std: 20.0}
    scenarios:
      - stretch:gps=jump@0.8/6-14
      - stretch:gps=freeze@0.8/6-14
      - stretch:gps=dropout@0.8/6-14
      - stretch:gps=drift@0.8/6-14
      - stretch:gps=noise@0.8/6-14
      - stretch:left=bars@0.8/6-14
      - stretch:left=blackout@0.8/6-14
      - stretch:left=frozen@0.8/6-14
      - stretch:left=blur@0.8/6-14
      - stretch:left=overexposure@0.8/6-14
      - stretch:left=noise@0.8/6-14
      - stretch:right=bars@0.8/6-14
      - stretch:right=blackout@0.8/6-14
      - stretch:right=frozen@0.8/6-14
      - stretch:right=blur@0.8/6-14
      - stretch:right=overexposure@0.8/6-14
      - stretch:right=noise@0.8/6-14
      - stretch:gps=dropout,left=blur@0.8/6-14
      - stretch:left=noise,right=overexposure@0.8/6-14
      - stretch:gps=drift,left=overexposure,right=frozen@0.8/6-14
      - stretch:gps=jump,left=blackout,right=noise@0.8/6-14
      - stretch:gps=freeze,left=frozen,right=blur@0.8/6-14
      - stretch:gps=dropout,left=frozen,right=frozen@0.8/6-14
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [61, 62]
    config:
      track: {straight_length_m: 20.0, radius_m: 6.5, width_m: 2.5}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 3.0, drift_rate_mps: 0.1,
            noise_position_std_m: 0.4, noise_yaw_std_rad: 0.12}
      cameras: {bar_period_px: 6, bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 2.0,
                noise_std: 20.0}
    laps: 3
    scenarios: [clean]
