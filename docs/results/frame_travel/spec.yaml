# MonitorConfig.frame_min_travel_m = 0.025 (off by default): below the frame monitor's judging
# speed a frame is judged once the car has moved 2.5 cm since the last frame that changed.
# Every grid of fault_matrix_unseen4 and the frozen / blackout / clean conditions of
# fault_matrix_unseen3, and fault_matrix_release's unseen_stop grid, against the same drives
# without it (fault_matrix_unseen4_timing, fault_matrix_unseen3_timing, fault_matrix_release:
# the same code, 2b9d727 and later). Chosen on the frozen-camera misses of the two unseen
# sets and that grid, so none is held out for it; fixed before any drive of it. Rule
# for recommending it as a default (a later session, after the full matrix and the paper
# schedule with it): no drive criterion that holds without it fails, no detection pair that
# holds without it fails, and the frozen cameras' driven share falls.
#   ebnn-drake campaign --spec docs/results/frame_travel/spec.yaml --out runs/campaigns/frame_travel
name: frame_travel
learner_sets:
- name: shipped
  models: shipped
drives:
- name: unseen4_constant
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_min_travel_m: 0.025
  seeds:
  - 41
  - 42
  config:
    track:
      straight_length_m: 10.0
      radius_m: 8.0
      width_m: 2.3
    gps:
      jump_min_offset_m: 0.5
      jump_max_offset_m: 1.5
      drift_rate_mps: 0.12
      noise_position_std_m: 0.25
      noise_yaw_std_rad: 0.08
    cameras:
      bar_thickness_px: 2
      blur_kernel_px: 9
      overexposure_gain: 2.2
      noise_std: 25.0
  scenarios:
  - stretch:gps=jump@1/4-12
  - stretch:gps=freeze@1/4-12
  - stretch:gps=dropout@1/4-12
  - stretch:gps=drift@1/4-12
  - stretch:gps=noise@1/4-12
  - stretch:left=bars@1/4-12
  - stretch:left=blackout@1/4-12
  - stretch:left=frozen@1/4-12
  - stretch:left=blur@1/4-12
  - stretch:left=overexposure@1/4-12
  - stretch:left=noise@1/4-12
  - stretch:right=bars@1/4-12
  - stretch:right=blackout@1/4-12
  - stretch:right=frozen@1/4-12
  - stretch:right=blur@1/4-12
  - stretch:right=overexposure@1/4-12
  - stretch:right=noise@1/4-12
  - stretch:gps=freeze,left=noise@1/4-12
  - stretch:gps=noise,right=overexposure@1/4-12
  - stretch:left=blur,right=frozen@1/4-12
  - stretch:gps=jump,left=frozen,right=noise@1/4-12
  - stretch:gps=noise,left=bars,right=frozen@1/4-12
  - stretch:gps=drift,left=blackout,right=overexposure@1/4-12
- name: unseen4_intermittent
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_min_travel_m: 0.025
  seeds:
  - 41
  - 42
  config:
    track:
      straight_length_m: 10.0
      radius_m: 8.0
      width_m: 2.3
    gps:
      jump_min_offset_m: 0.5
      jump_max_offset_m: 1.5
      drift_rate_mps: 0.12
      noise_position_std_m: 0.25
      noise_yaw_std_rad: 0.08
    cameras:
      bar_thickness_px: 2
      blur_kernel_px: 9
      overexposure_gain: 2.2
      noise_std: 25.0
  scenarios:
  - stretch:gps=jump@0.4/4-12
  - stretch:gps=freeze@0.4/4-12
  - stretch:gps=dropout@0.4/4-12
  - stretch:gps=drift@0.4/4-12
  - stretch:gps=noise@0.4/4-12
  - stretch:left=bars@0.4/4-12
  - stretch:left=blackout@0.4/4-12
  - stretch:left=frozen@0.4/4-12
  - stretch:left=blur@0.4/4-12
  - stretch:left=overexposure@0.4/4-12
  - stretch:left=noise@0.4/4-12
  - stretch:right=bars@0.4/4-12
  - stretch:right=blackout@0.4/4-12
  - stretch:right=frozen@0.4/4-12
  - stretch:right=blur@0.4/4-12
  - stretch:right=overexposure@0.4/4-12
  - stretch:right=noise@0.4/4-12
  - stretch:gps=freeze,left=noise@0.4/4-12
  - stretch:gps=noise,right=overexposure@0.4/4-12
  - stretch:left=blur,right=frozen@0.4/4-12
  - stretch:gps=jump,left=frozen,right=noise@0.4/4-12
  - stretch:gps=noise,left=bars,right=frozen@0.4/4-12
  - stretch:gps=drift,left=blackout,right=overexposure@0.4/4-12
- name: unseen4_clean
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_min_travel_m: 0.025
  seeds:
  - 41
  - 42
  config:
    track:
      straight_length_m: 10.0
      radius_m: 8.0
      width_m: 2.3
    gps:
      jump_min_offset_m: 0.5
      jump_max_offset_m: 1.5
      drift_rate_mps: 0.12
      noise_position_std_m: 0.25
      noise_yaw_std_rad: 0.08
    cameras:
      bar_thickness_px: 2
      blur_kernel_px: 9
      overexposure_gain: 2.2
      noise_std: 25.0
  laps: 3
  scenarios:
  - clean
- name: unseen3_constant
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_min_travel_m: 0.025
  seeds:
  - 31
  - 32
  config:
    track:
      straight_length_m: 22.0
      radius_m: 4.5
      width_m: 3.2
    gps:
      jump_min_offset_m: 1.0
      jump_max_offset_m: 2.5
      drift_rate_mps: 0.08
      noise_position_std_m: 0.4
      noise_yaw_std_rad: 0.12
    cameras:
      bar_thickness_px: 3
      blur_kernel_px: 5
      overexposure_gain: 1.8
      noise_std: 15.0
  scenarios:
  - stretch:left=blackout@1/6-16
  - stretch:left=frozen@1/6-16
  - stretch:right=blackout@1/6-16
  - stretch:right=frozen@1/6-16
  - stretch:gps=jump,right=frozen@1/6-16
  - stretch:left=frozen,right=bars@1/6-16
  - stretch:gps=dropout,left=overexposure,right=frozen@1/6-16
  - stretch:gps=noise,left=noise,right=blackout@1/6-16
- name: unseen3_intermittent
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_min_travel_m: 0.025
  seeds:
  - 31
  - 32
  config:
    track:
      straight_length_m: 22.0
      radius_m: 4.5
      width_m: 3.2
    gps:
      jump_min_offset_m: 1.0
      jump_max_offset_m: 2.5
      drift_rate_mps: 0.08
      noise_position_std_m: 0.4
      noise_yaw_std_rad: 0.12
    cameras:
      bar_thickness_px: 3
      blur_kernel_px: 5
      overexposure_gain: 1.8
      noise_std: 15.0
  scenarios:
  - stretch:left=blackout@0.5/6-16
  - stretch:left=frozen@0.5/6-16
  - stretch:right=blackout@0.5/6-16
  - stretch:right=frozen@0.5/6-16
  - stretch:gps=jump,right=frozen@0.5/6-16
  - stretch:left=frozen,right=bars@0.5/6-16
  - stretch:gps=dropout,left=overexposure,right=frozen@0.5/6-16
  - stretch:gps=noise,left=noise,right=blackout@0.5/6-16
- name: unseen3_clean
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_min_travel_m: 0.025
  seeds:
  - 31
  - 32
  config:
    track:
      straight_length_m: 22.0
      radius_m: 4.5
      width_m: 3.2
    gps:
      jump_min_offset_m: 1.0
      jump_max_offset_m: 2.5
      drift_rate_mps: 0.08
      noise_position_std_m: 0.4
      noise_yaw_std_rad: 0.12
    cameras:
      bar_thickness_px: 3
      blur_kernel_px: 5
      overexposure_gain: 1.8
      noise_std: 15.0
  laps: 3
  scenarios:
  - clean
- name: unseen_stop
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_min_travel_m: 0.025
  seeds:
  - 7
  - 8
  config:
    track:
      straight_length_m: 12.0
      radius_m: 5.5
      width_m: 2.8
    gps:
      jump_min_offset_m: 0.5
      jump_max_offset_m: 3.0
      drift_rate_mps: 0.1
      noise_position_std_m: 0.5
      noise_yaw_std_rad: 0.15
    cameras:
      bar_thickness_px: 2
      blur_kernel_px: 5
      overexposure_gain: 2.0
      noise_std: 20.0
  scenarios:
  - stretch:gps=jump,left=frozen,right=blur@0.5/8-20
  - stretch:gps=jump,left=frozen,right=blur@1/8-20
