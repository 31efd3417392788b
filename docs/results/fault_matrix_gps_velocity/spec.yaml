# The GPS conditions of docs/results/fault_matrix_gps_return (the same learners, seeds,
# selector and scenarios) with the GPS monitor checking each fix's velocity against the last
# passed fix carried through the applied controls (`gps_max_velocity_innovation_mps: 0.1`,
# within the 2 s window; 0 is no check, as in that campaign, which is this one's ablation).
# The limit is about twice the largest clean difference (53 mm/s over 109 069 ticks of the
# fault_matrix_speed_gate drives without a GPS fault, every lag of 1 to 40 ticks), fixed
# before this ran.
#   ebnn-drake campaign --spec docs/results/fault_matrix_gps_velocity/spec.yaml --out runs/campaigns/fault_matrix_gps_velocity
name: fault_matrix_gps_velocity
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2, gps_max_velocity_innovation_mps: 0.1}}]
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
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2, gps_max_velocity_innovation_mps: 0.1}}]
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
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2, gps_max_velocity_innovation_mps: 0.1}}]
    seeds: [0]
    replay: false
    laps: 3
    scenarios: [clean]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2, gps_max_velocity_innovation_mps: 0.1}}]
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
