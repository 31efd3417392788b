# The fault matrix's default grids and the unseen stop condition (the drives of
# docs/results/fault_matrix_release/spec.yaml: drive seeds 0-2, 208 drives) at the defaults of
# 2026-12-25 (the GPS monitor's ramp test and gps_return_nearer included): issue #9's criteria
# measured once more on what ships, against docs/results/frame_repeat/matrix (the defaults
# before the ramp). No decision pending.
#   ebnn-drake campaign --spec docs/results/defaults_2026-12-25/matrix.yaml --out runs/campaigns/defaults_matrix
name: defaults_matrix
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    scenarios:
      - stretch:gps=jump@1
      - stretch:gps=freeze@1
      - stretch:gps=dropout@1
      - stretch:gps=drift@1
      - stretch:gps=noise@1
      - stretch:left=bars@1
      - stretch:left=blackout@1
      - stretch:left=frozen@1
      - stretch:left=blur@1
      - stretch:left=overexposure@1
      - stretch:left=noise@1
      - stretch:right=bars@1
      - stretch:right=blackout@1
      - stretch:right=frozen@1
      - stretch:right=blur@1
      - stretch:right=overexposure@1
      - stretch:right=noise@1
      - stretch:gps=jump,left=bars@1
      - stretch:gps=jump,right=bars@1
      - stretch:left=bars,right=bars@1
      - stretch:gps=jump,left=bars,right=bars@1
      - stretch:gps=freeze,left=blackout@1
      - stretch:gps=freeze,right=blackout@1
      - stretch:left=blackout,right=blackout@1
      - stretch:gps=freeze,left=blackout,right=blackout@1
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    scenarios:
      - stretch:gps=jump@0.7
      - stretch:gps=freeze@0.7
      - stretch:gps=dropout@0.7
      - stretch:gps=drift@0.7
      - stretch:gps=noise@0.7
      - stretch:left=bars@0.7
      - stretch:left=blackout@0.7
      - stretch:left=frozen@0.7
      - stretch:left=blur@0.7
      - stretch:left=overexposure@0.7
      - stretch:left=noise@0.7
      - stretch:right=bars@0.7
      - stretch:right=blackout@0.7
      - stretch:right=frozen@0.7
      - stretch:right=blur@0.7
      - stretch:right=overexposure@0.7
      - stretch:right=noise@0.7
      - stretch:gps=jump,left=bars@0.7
      - stretch:gps=jump,right=bars@0.7
      - stretch:left=bars,right=bars@0.7
      - stretch:gps=jump,left=bars,right=bars@0.7
      - stretch:gps=freeze,left=blackout@0.7
      - stretch:gps=freeze,right=blackout@0.7
      - stretch:left=blackout,right=blackout@0.7
      - stretch:gps=freeze,left=blackout,right=blackout@0.7
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    laps: 3
    scenarios: [clean]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    config:
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
      cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
    scenarios:
      - stretch:gps=jump@1
      - stretch:gps=freeze@1
      - stretch:gps=dropout@1
      - stretch:gps=drift@1
      - stretch:gps=noise@1
      - stretch:left=bars@1
      - stretch:left=blackout@1
      - stretch:left=frozen@1
      - stretch:left=blur@1
      - stretch:left=overexposure@1
      - stretch:left=noise@1
      - stretch:right=bars@1
      - stretch:right=blackout@1
      - stretch:right=frozen@1
      - stretch:right=blur@1
      - stretch:right=overexposure@1
      - stretch:right=noise@1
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
