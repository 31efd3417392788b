# The GPS drift drives of spec.yaml (constant, intermittent, mild; drive seeds 0-2) with the
# window shift off (gps_max_shift_m: 0, the GPS monitor's rule before it), on the same
# machine in the same session: the baseline the shift is compared against (drives from
# another day's VM differ by float rounding in the closed loop). On the other GPS faults the
# shift's flags are compared by replaying the monitor on their logged fixes.
#   ebnn-drake campaign --spec docs/results/gps_window_shift/off.yaml --out runs/campaigns/gps_window_shift_off
name: gps_window_shift_off
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true, gps_max_shift_m: 0.0}}]
    seeds: [0, 1, 2]
    replay: false
    scenarios: ["stretch:gps=drift@1"]
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true, gps_max_shift_m: 0.0}}]
    seeds: [0, 1, 2]
    replay: false
    scenarios: ["stretch:gps=drift@0.7"]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true, gps_max_shift_m: 0.0}}]
    seeds: [0, 1, 2]
    replay: false
    config:
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
      cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
    scenarios: ["stretch:gps=drift@1"]
