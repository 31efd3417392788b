# The GPS freeze conditions of docs/results/fault_matrix_gps_velocity (the same learners,
# seeds, selector and scenarios) and its clean drives, with the GPS monitor flagging a fix
# that repeats the one before in every number (`gps_flag_repeated_fix`, now the default;
# false is the rule of that campaign, which is this one's ablation). Fixed before this ran,
# from the logs of the fault-matrix drives: none of their 723 k clean ticks repeated its fix
# (the GPS noise changes every number), every stale one did. Replayed on that campaign's
# other 81 drives and on the camera-only drives of fault_matrix_speed_gate the rule changes
# no flag (replay_*.json here), so those drives stand for it.
#   ebnn-drake campaign --spec docs/results/fault_matrix_gps_repeat/spec.yaml --out runs/campaigns/fault_matrix_gps_repeat
name: fault_matrix_gps_repeat
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true, gps_flag_repeated_fix: true}}]
    seeds: [0]
    replay: false
    scenarios:
      - stretch:gps=freeze@1
      - stretch:gps=freeze,left=blackout@1
      - stretch:gps=freeze,right=blackout@1
      - stretch:gps=freeze,left=blackout,right=blackout@1
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true, gps_flag_repeated_fix: true}}]
    seeds: [0]
    replay: false
    scenarios:
      - stretch:gps=freeze@0.7
      - stretch:gps=freeze,left=blackout@0.7
      - stretch:gps=freeze,right=blackout@0.7
      - stretch:gps=freeze,left=blackout,right=blackout@0.7
  # No clean run may engage the fail-safe.
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true, gps_flag_repeated_fix: true}}]
    seeds: [0]
    replay: false
    laps: 3
    scenarios: [clean]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true, gps_flag_repeated_fix: true}}]
    seeds: [0]
    replay: false
    config:
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
      cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
    scenarios:
      - stretch:gps=freeze@1
  # Two more drive seeds (other GPS noise draws, other fault draws) for the freeze alone, the
  # freeze's worst condition and the clean drives (added after the first 30 drives, before
  # these ran).
  - name: more_seeds
    selectors: [{density_gate: true, monitors: {enabled: true, gps_flag_repeated_fix: true}}]
    seeds: [1, 2]
    replay: false
    laps: 3
    scenarios:
      - stretch:gps=freeze@1
      - stretch:gps=freeze,left=blackout,right=blackout@0.7
      - clean
