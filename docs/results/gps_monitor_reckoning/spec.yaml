# The GPS monitor with the reckoning anchor (GpsInnovationMonitor: a fix is checked against
# the fixes of its 2 s window that the monitor passed, and against the state carried from the
# last passed fix through the applied controls, so the returned stream is trusted at once),
# on every fault_matrix_gate condition with a GPS fault, the clean drives and the paper
# schedule: the same learners (3 training seeds x 1 drive seed), selector and scenarios as
# docs/results/fault_matrix_gate, which measured the monitor before (the window alone;
# `monitors: {gps_reckoning_max_s: 0}` is that rule). Settings fixed before measuring (the
# reckoning's growth and limit from clean data: config.MonitorConfig).
#   ebnn-drake campaign --spec docs/results/gps_monitor_reckoning/spec.yaml --out runs/campaigns/gps_monitor_reckoning
name: gps_monitor_reckoning
learner_sets:
  - {name: s0, group: shipped, models: shipped}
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
      - stretch:gps=jump,left=bars@1
      - stretch:gps=jump,right=bars@1
      - stretch:gps=jump,left=bars,right=bars@1
      - stretch:gps=freeze,left=blackout@1
      - stretch:gps=freeze,right=blackout@1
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
      - stretch:gps=jump,left=bars@0.7
      - stretch:gps=jump,right=bars@0.7
      - stretch:gps=jump,left=bars,right=bars@0.7
      - stretch:gps=freeze,left=blackout@0.7
      - stretch:gps=freeze,right=blackout@0.7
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
