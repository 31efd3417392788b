# The same 81 drives as spec.yaml with the window shift off (gps_max_shift_m: 0, the GPS
# monitor's rule before it), on the same machine in the same session: the baseline the shift
# is compared against (drives from another day's VM differ by float rounding in the closed loop).
#   ebnn-drake campaign --spec docs/results/gps_window_shift/off.yaml --out runs/campaigns/gps_window_shift_off
name: gps_window_shift_off
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true, gps_max_shift_m: 0.0}}]
    seeds: [0, 1, 2]
    replay: false
    scenarios: ["stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1", "stretch:gps=jump,left=bars@1", "stretch:gps=jump,right=bars@1", "stretch:gps=jump,left=bars,right=bars@1", "stretch:gps=freeze,left=blackout@1", "stretch:gps=freeze,right=blackout@1", "stretch:gps=freeze,left=blackout,right=blackout@1"]
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true, gps_max_shift_m: 0.0}}]
    seeds: [0, 1, 2]
    replay: false
    scenarios: ["stretch:gps=jump@0.7", "stretch:gps=freeze@0.7", "stretch:gps=dropout@0.7", "stretch:gps=drift@0.7", "stretch:gps=noise@0.7", "stretch:gps=jump,left=bars@0.7", "stretch:gps=jump,right=bars@0.7", "stretch:gps=jump,left=bars,right=bars@0.7", "stretch:gps=freeze,left=blackout@0.7", "stretch:gps=freeze,right=blackout@0.7", "stretch:gps=freeze,left=blackout,right=blackout@0.7"]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true, gps_max_shift_m: 0.0}}]
    seeds: [0, 1, 2]
    replay: false
    config:
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
      cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
    scenarios: ["stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1"]
