# The fault matrix's drift drives (the only ones whose GPS flags the ramp test changes when
# replayed on runs/campaigns/frame_repeat_matrix: replay/matrix.json) at the defaults with
# gps_max_ramp_m = 0.03, against the same drives there (its grids of the same names).
#   ebnn-drake campaign --spec docs/results/gps_ramp/matrix_drift.yaml --out runs/campaigns/gps_ramp_matrix
name: gps_ramp_matrix
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true, frame_flag_repeats: true, frame_min_travel_m: 0.025, gps_max_ramp_m: 0.03}}]
    seeds: [0, 1, 2]
    scenarios: [stretch:gps=drift@1]
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true, frame_flag_repeats: true, frame_min_travel_m: 0.025, gps_max_ramp_m: 0.03}}]
    seeds: [0, 1, 2]
    scenarios: [stretch:gps=drift@0.7]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true, frame_flag_repeats: true, frame_min_travel_m: 0.025, gps_max_ramp_m: 0.03}}]
    seeds: [0, 1, 2]
    config:
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
      cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
    scenarios: [stretch:gps=drift@1]
