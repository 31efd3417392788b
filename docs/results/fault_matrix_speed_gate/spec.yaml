# The fault matrix of docs/results/fault_matrix_gate (the same learners, 3 training seeds x 1
# drive seed, the same selector and scenarios) with the frame-change monitors' speed gate made
# after it: FrameChangeMonitor does not judge the frames of a car standing still, by the GPS
# monitor's estimate of its speed (`monitors: {frame_min_speed_mps: 0}`: judged, as before,
# so that report is its ablation). Its setting was fixed from clean data before this ran.
# (The GPS monitor's reckoning anchor, tried in single drives first, stays off: design §6.)
#   ebnn-drake campaign --spec docs/results/fault_matrix_speed_gate/spec.yaml --out runs/campaigns/fault_matrix_speed_gate
name: fault_matrix_speed_gate
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
  # Table I with the gate and monitors (the same learners without them: paper_launches).
  - name: paper
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    scenarios: [paper]
    seeds: [0]
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0]
    replay: false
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
    seeds: [0]
    replay: false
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
  # No clean run may engage the fail-safe.
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0]
    replay: false
    laps: 3
    scenarios: [clean]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true}}]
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
