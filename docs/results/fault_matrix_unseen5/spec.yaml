# A fifth set of what no method was chosen on, fixed after MonitorConfig.frame_min_travel_m and
# MonitorConfig.departure_grip_action were measured for a default (docs/results/frame_travel,
# docs/results/grip_brake) and before any drive of it: drive seeds 51 and 52, an oval none of
# the other grids drives (16 m straights, 5 m radius, 2.6 m wide), the faults from 5 s to 15 s
# at p = 1 and p = 0.6, severities between the matrix's default and mild ends other than the
# other unseen sets' (jumps 0.75-2 m, drift 0.15 m/s, GPS noise 0.6 m / 0.2 rad; bars 2 px,
# blur 7 px, overexposure 2.5x, pixel noise 30) and six other combinations. The defaults of
# the commit it runs at (its README names it). Nothing is tuned on it.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen5/spec.yaml --out runs/campaigns/fault_matrix_unseen5
name: fault_matrix_unseen5
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [51, 52]
    config:
      track: {straight_length_m: 16.0, radius_m: 5.0, width_m: 2.6}
      gps: {jump_min_offset_m: 0.75, jump_max_offset_m: 2.0, drift_rate_mps: 0.15,
            noise_position_std_m: 0.6, noise_yaw_std_rad: 0.2}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 7, overexposure_gain: 2.5, noise_std: 30.0}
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
      - stretch:gps=dropout,right=noise@1/5-15
      - stretch:left=overexposure,right=blur@1/5-15
      - stretch:gps=drift,left=frozen@1/5-15
      - stretch:gps=freeze,left=blur,right=bars@1/5-15
      - stretch:gps=jump,left=noise,right=frozen@1/5-15
      - stretch:gps=noise,left=frozen,right=blackout@1/5-15
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [51, 52]
    config:
      track: {straight_length_m: 16.0, radius_m: 5.0, width_m: 2.6}
      gps: {jump_min_offset_m: 0.75, jump_max_offset_m: 2.0, drift_rate_mps: 0.15,
            noise_position_std_m: 0.6, noise_yaw_std_rad: 0.2}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 7, overexposure_gain: 2.5, noise_std: 30.0}
    scenarios:
      - stretch:gps=jump@0.6/5-15
      - stretch:gps=freeze@0.6/5-15
      - stretch:gps=dropout@0.6/5-15
      - stretch:gps=drift@0.6/5-15
      - stretch:gps=noise@0.6/5-15
      - stretch:left=bars@0.6/5-15
      - stretch:left=blackout@0.6/5-15
      - stretch:left=frozen@0.6/5-15
      - stretch:left=blur@0.6/5-15
      - stretch:left=overexposure@0.6/5-15
      - stretch:left=noise@0.6/5-15
      - stretch:right=bars@0.6/5-15
      - stretch:right=blackout@0.6/5-15
      - stretch:right=frozen@0.6/5-15
      - stretch:right=blur@0.6/5-15
      - stretch:right=overexposure@0.6/5-15
      - stretch:right=noise@0.6/5-15
      - stretch:gps=dropout,right=noise@0.6/5-15
      - stretch:left=overexposure,right=blur@0.6/5-15
      - stretch:gps=drift,left=frozen@0.6/5-15
      - stretch:gps=freeze,left=blur,right=bars@0.6/5-15
      - stretch:gps=jump,left=noise,right=frozen@0.6/5-15
      - stretch:gps=noise,left=frozen,right=blackout@0.6/5-15
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [51, 52]
    config:
      track: {straight_length_m: 16.0, radius_m: 5.0, width_m: 2.6}
      gps: {jump_min_offset_m: 0.75, jump_max_offset_m: 2.0, drift_rate_mps: 0.15,
            noise_position_std_m: 0.6, noise_yaw_std_rad: 0.2}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 7, overexposure_gain: 2.5, noise_std: 30.0}
    laps: 3
    scenarios: [clean]
