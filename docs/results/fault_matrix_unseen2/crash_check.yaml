# The one GPS-noise event that took three drives of fault_matrix_unseen2 off the track (drive
# seed 21, p = 0.3: the same noise draws in all three), driven again with each of today's new
# rules off in turn, to see whether one of them caused it. Not a tuning grid.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen2/crash_check.yaml --out runs/campaigns/unseen2_crash_check
name: unseen2_crash_check
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: crash
    selectors:
      - {density_gate: true, monitors: {enabled: true}}
      - {density_gate: true, monitors: {enabled: true}, fail_safe_trust_s: 0.0}
      - {density_gate: true, monitors: {enabled: true, departure_needs_outward: false}}
      - {density_gate: true, monitors: {enabled: true, frame_stale_until_change: false}, fail_safe_trust_s: 0.0}
    seeds: [21]
    config:
      track: {straight_length_m: 18.0, radius_m: 7.5, width_m: 2.4}
      gps: {jump_min_offset_m: 2.0, jump_max_offset_m: 4.0, drift_rate_mps: 0.15,
            noise_position_std_m: 0.3, noise_yaw_std_rad: 0.1}
      cameras: {bar_thickness_px: 4, blur_kernel_px: 7, overexposure_gain: 2.5, noise_std: 30.0}
    scenarios: ["stretch:gps=noise@0.3/5-15"]
