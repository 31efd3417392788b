# The GPS-noise event that took three drives of fault_matrix_unseen2 off the track (drive
# seed 21, p = 0.3; crash_check.yaml), driven with MonitorConfig.gps_check_fix_yaw (every
# fix's yaw judged against the carried state's) and without it (the rule before), the
# cameras clean and both frozen as in the three drives that left the track.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen2/yaw_check.yaml --out runs/campaigns/unseen2_yaw_check
name: unseen2_yaw_check
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: crash
    selectors:
      - {density_gate: true, monitors: {enabled: true}}
      - {density_gate: true, monitors: {enabled: true, gps_check_fix_yaw: false}}
    seeds: [21]
    config:
      track: {straight_length_m: 18.0, radius_m: 7.5, width_m: 2.4}
      gps: {jump_min_offset_m: 2.0, jump_max_offset_m: 4.0, drift_rate_mps: 0.15,
            noise_position_std_m: 0.3, noise_yaw_std_rad: 0.1}
      cameras: {bar_thickness_px: 4, blur_kernel_px: 7, overexposure_gain: 2.5, noise_std: 30.0}
    scenarios: ["stretch:gps=noise@0.3/5-15", "stretch:gps=noise,right=frozen@0.3/5-15",
                "stretch:gps=noise,left=frozen,right=frozen@0.3/5-15"]
