# MonitorConfig.frame_flag_repeats (off by default): a frame equal in every pixel to the one a
# tick before is suspect as soon as the car moves (estimated speed >= frame_travel_min_speed_mps),
# before the car has moved frame_min_travel_m. A screen, fixed before any drive of it, on every
# condition with a frozen camera of fault_matrix_unseen5 and fault_matrix_unseen6 (both
# development sets for it: their misses are what it is for) and their clean drives; against
# runs/campaigns/stop_estimate_matrix (unseen5_*; the defaults but frame_travel_min_speed_mps,
# which acts on none of its drives) and runs/campaigns/fault_matrix_unseen6 (today's defaults).
# Rule for going on to the full matrix, the paper schedule and a held-out set: no drive
# criterion that holds without it fails, no frame flag on a camera tick without a camera fault,
# and the frozen cameras' material ticks driven fall.
#   ebnn-drake campaign --spec docs/results/frame_repeat/spec.yaml --out runs/campaigns/frame_repeat
name: frame_repeat
learner_sets:
- name: shipped
  models: shipped
drives:
- name: unseen5_constant
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_flag_repeats: true
  seeds:
  - 51
  - 52
  config:
    track:
      straight_length_m: 16.0
      radius_m: 5.0
      width_m: 2.6
    gps:
      jump_min_offset_m: 0.75
      jump_max_offset_m: 2.0
      drift_rate_mps: 0.15
      noise_position_std_m: 0.6
      noise_yaw_std_rad: 0.2
    cameras:
      bar_thickness_px: 2
      blur_kernel_px: 7
      overexposure_gain: 2.5
      noise_std: 30.0
  scenarios:
  - stretch:left=frozen@1/5-15
  - stretch:right=frozen@1/5-15
  - stretch:gps=drift,left=frozen@1/5-15
  - stretch:gps=jump,left=noise,right=frozen@1/5-15
  - stretch:gps=noise,left=frozen,right=blackout@1/5-15
- name: unseen5_intermittent
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_flag_repeats: true
  seeds:
  - 51
  - 52
  config:
    track:
      straight_length_m: 16.0
      radius_m: 5.0
      width_m: 2.6
    gps:
      jump_min_offset_m: 0.75
      jump_max_offset_m: 2.0
      drift_rate_mps: 0.15
      noise_position_std_m: 0.6
      noise_yaw_std_rad: 0.2
    cameras:
      bar_thickness_px: 2
      blur_kernel_px: 7
      overexposure_gain: 2.5
      noise_std: 30.0
  scenarios:
  - stretch:left=frozen@0.6/5-15
  - stretch:right=frozen@0.6/5-15
  - stretch:gps=drift,left=frozen@0.6/5-15
  - stretch:gps=jump,left=noise,right=frozen@0.6/5-15
  - stretch:gps=noise,left=frozen,right=blackout@0.6/5-15
- name: unseen5_clean
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_flag_repeats: true
  seeds:
  - 51
  - 52
  config:
    track:
      straight_length_m: 16.0
      radius_m: 5.0
      width_m: 2.6
    gps:
      jump_min_offset_m: 0.75
      jump_max_offset_m: 2.0
      drift_rate_mps: 0.15
      noise_position_std_m: 0.6
      noise_yaw_std_rad: 0.2
    cameras:
      bar_thickness_px: 2
      blur_kernel_px: 7
      overexposure_gain: 2.5
      noise_std: 30.0
  laps: 3
  scenarios:
  - clean
- name: unseen6_constant
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_flag_repeats: true
  seeds:
  - 61
  - 62
  config:
    track:
      straight_length_m: 20.0
      radius_m: 6.5
      width_m: 2.5
    gps:
      jump_min_offset_m: 0.5
      jump_max_offset_m: 3.0
      drift_rate_mps: 0.1
      noise_position_std_m: 0.4
      noise_yaw_std_rad: 0.12
    cameras:
      bar_period_px: 6
      bar_thickness_px: 2
      blur_kernel_px: 5
      overexposure_gain: 2.0
      noise_std: 20.0
  scenarios:
  - stretch:left=frozen@1/6-14
  - stretch:right=frozen@1/6-14
  - stretch:gps=drift,left=overexposure,right=frozen@1/6-14
  - stretch:gps=freeze,left=frozen,right=blur@1/6-14
  - stretch:gps=dropout,left=frozen,right=frozen@1/6-14
- name: unseen6_intermittent
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_flag_repeats: true
  seeds:
  - 61
  - 62
  config:
    track:
      straight_length_m: 20.0
      radius_m: 6.5
      width_m: 2.5
    gps:
      jump_min_offset_m: 0.5
      jump_max_offset_m: 3.0
      drift_rate_mps: 0.1
      noise_position_std_m: 0.4
      noise_yaw_std_rad: 0.12
    cameras:
      bar_period_px: 6
      bar_thickness_px: 2
      blur_kernel_px: 5
      overexposure_gain: 2.0
      noise_std: 20.0
  scenarios:
  - stretch:left=frozen@0.8/6-14
  - stretch:right=frozen@0.8/6-14
  - stretch:gps=drift,left=overexposure,right=frozen@0.8/6-14
  - stretch:gps=freeze,left=frozen,right=blur@0.8/6-14
  - stretch:gps=dropout,left=frozen,right=frozen@0.8/6-14
- name: unseen6_clean
  selectors:
  - density_gate: true
    monitors:
      enabled: true
      frame_flag_repeats: true
  seeds:
  - 61
  - 62
  config:
    track:
      straight_length_m: 20.0
      radius_m: 6.5
      width_m: 2.5
    gps:
      jump_min_offset_m: 0.5
      jump_max_offset_m: 3.0
      drift_rate_mps: 0.1
      noise_position_std_m: 0.4
      noise_yaw_std_rad: 0.12
    cameras:
      bar_period_px: 6
      bar_thickness_px: 2
      blur_kernel_px: 5
      overexposure_gain: 2.0
      noise_std: 20.0
  laps: 3
  scenarios:
  - clean
