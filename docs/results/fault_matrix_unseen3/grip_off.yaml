# The conditions of fault_matrix_unseen3 whose drives spent more than 2 % of their ticks in
# the fail-safe with the departure rule (SelectorConfig.departure_counts_as_distrust: false),
# driven again without the departure monitor's grip check (departure_grip_fraction: 0), to
# see whether the stops it called were needed: does the car stay on the track without them?
# An ablation on a set already seen, not a tuning grid.
#   ebnn-drake campaign --spec docs/results/fault_matrix_unseen3/grip_off.yaml --out runs/campaigns/unseen3_grip_off
name: unseen3_grip_off
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: grip_off
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_fraction: 0.0}}]
    seeds: [31, 32]
    config:
      track: {straight_length_m: 22.0, radius_m: 4.5, width_m: 3.2}
      gps: {jump_min_offset_m: 1.0, jump_max_offset_m: 2.5, drift_rate_mps: 0.08,
            noise_position_std_m: 0.4, noise_yaw_std_rad: 0.12}
      cameras: {bar_thickness_px: 3, blur_kernel_px: 5, overexposure_gain: 1.8, noise_std: 15.0}
    scenarios:
      - stretch:gps=jump@1/6-16
      - stretch:gps=freeze@1/6-16
      - stretch:gps=dropout@1/6-16
      - stretch:gps=noise@1/6-16
      - stretch:gps=jump,right=frozen@1/6-16
      - stretch:gps=jump,right=frozen@0.5/6-16
      - stretch:left=frozen,right=bars@0.5/6-16
