# The GPS conditions of docs/results/fault_matrix_gps_velocity (the same learners, seeds,
# selector and scenarios) with the velocity check made for up to 20 s after the last passed
# fix instead of 2 s (`gps_velocity_max_s: 20`): the clean fixes' velocity, carried through
# the logged controls, parts from the later fixes by at most 41 mm/s at lags of 5, 10 and 20 s
# (the same 123 drives without a GPS fault), measured before this ran. In that campaign the
# GPS freeze's remaining misses (all three faulted at p = 0.7, a 10 s window) can come from
# the check lapsing 2 s into the window.
#   ebnn-drake campaign --spec docs/results/fault_matrix_gps_velocity_20s/spec.yaml --out runs/campaigns/fault_matrix_gps_velocity_20s
name: fault_matrix_gps_velocity_20s
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2, gps_max_velocity_innovation_mps: 0.1, gps_velocity_max_s: 20.0}}]
    seeds: [0]
    replay: false
    scenarios:
      - stretch:gps=jump@1
      - stretch:gps=freeze@1
      - stretch:gps=dropout@1
      - stretch:gps=drift@1
      - stretch:gps=noise@1
      - stretch:gps=jump,left=bars@1
      - stretch:gps=jump,right=bars@1
      - stretch:gps=jump,left=bars,right=bars@1
      - stretch:gps=freeze,left=blackout@1
      - stretch:gps=freeze,right=blackout@1
      - stretch:gps=freeze,left=blackout,right=blackout@1
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2, gps_max_velocity_innovation_mps: 0.1, gps_velocity_max_s: 20.0}}]
    seeds: [0]
    replay: false
    scenarios:
      - stretch:gps=jump@0.7
      - stretch:gps=freeze@0.7
      - stretch:gps=dropout@0.7
      - stretch:gps=drift@0.7
      - stretch:gps=noise@0.7
      - stretch:gps=jump,left=bars@0.7
      - stretch:gps=jump,right=bars@0.7
      - stretch:gps=jump,left=bars,right=bars@0.7
      - stretch:gps=freeze,left=blackout@0.7
      - stretch:gps=freeze,right=blackout@0.7
      - stretch:gps=freeze,left=blackout,right=blackout@0.7
  # No clean run may engage the fail-safe.
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2, gps_max_velocity_innovation_mps: 0.1, gps_velocity_max_s: 20.0}}]
    seeds: [0]
    replay: false
    laps: 3
    scenarios: [clean]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2, gps_max_velocity_innovation_mps: 0.1, gps_velocity_max_s: 20.0}}]
    seeds: [0]
    replay: false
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
