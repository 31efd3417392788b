# The GPS conditions of docs/results/fault_matrix_speed_gate (the same learners, seeds,
# selector and scenarios: every grid's conditions with a GPS fault, and the clean laps) with
# the GPS monitor passing a returned stream again (`gps_reacquire_ticks: 2`: two fixes in a
# row that break off from the suspect ones and agree with the car's motion from the last
# passed fix under the applied controls; 0 is the window alone, as in that campaign, which is
# this one's ablation). The setting was fixed from unit cases and clean data before this ran.
#   ebnn-drake campaign --spec docs/results/fault_matrix_gps_return/spec.yaml --out runs/campaigns/fault_matrix_gps_return
name: fault_matrix_gps_return
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2}}]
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
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2}}]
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
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2}}]
    seeds: [0]
    replay: false
    laps: 3
    scenarios: [clean]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 2}}]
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
