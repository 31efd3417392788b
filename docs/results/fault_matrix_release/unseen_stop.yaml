# fault_matrix_release's unseen_stop grid again after the departure rule's first form, in
# which a standing car's velocity noise made it flicker in and out of the band, so that the
# stop still stood (the GPS learner trusted on half the ticks): moving out at 0.1 m/s or more
# is moving (track_departure_monitor.STANDING_MPS).
#   ebnn-drake campaign --spec docs/results/fault_matrix_release/unseen_stop.yaml --out runs/campaigns/unseen_stop_check
name: unseen_stop_check
learner_sets:
  - {name: shipped, models: shipped}
drives:
  # The unseen condition whose fail-safe stop, 0.63 m off a 2.8 m track's line, stood for
  # the rest of the drive under the rule before departure_needs_outward.
  - name: unseen_stop
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [7, 8]
    config:
      track: {straight_length_m: 12.0, radius_m: 5.5, width_m: 2.8}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 3.0, drift_rate_mps: 0.1,
            noise_position_std_m: 0.5, noise_yaw_std_rad: 0.15}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 2.0, noise_std: 20.0}
    scenarios:
      - stretch:gps=jump,left=frozen,right=blur@0.5/8-20
      - stretch:gps=jump,left=frozen,right=blur@1/8-20
