# The GPS monitor's window shift (MonitorConfig.gps_max_shift_m, on by default since this
# campaign; docs/design.md §6) in the loop: every drive of the default-oval fault matrix with
# a GPS fault (constant, intermittent and mild grids, drive seeds 0-2), the default selector
# with today's defaults. The drift drives without the shift: off.yaml (run on the same machine
# as the fault_matrix_ovals report whose GPS rows these are; README.md).
# Drives without a GPS fault and the paper drives are not rerun: replaying the monitor on
# their logged fixes, the shift changes no flag (416 726 clean ticks of 429 drives; the 12
# paper drives of density_variance), so they are what the defaults drive tick for tick.
# Settings fixed before it ran.
#   ebnn-drake campaign --spec docs/results/gps_window_shift/spec.yaml --out runs/campaigns/gps_window_shift
name: gps_window_shift
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    replay: false
    scenarios: ["stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1", "stretch:gps=jump,left=bars@1", "stretch:gps=jump,right=bars@1", "stretch:gps=jump,left=bars,right=bars@1", "stretch:gps=freeze,left=blackout@1", "stretch:gps=freeze,right=blackout@1", "stretch:gps=freeze,left=blackout,right=blackout@1"]
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    replay: false
    scenarios: ["stretch:gps=jump@0.7", "stretch:gps=freeze@0.7", "stretch:gps=dropout@0.7", "stretch:gps=drift@0.7", "stretch:gps=noise@0.7", "stretch:gps=jump,left=bars@0.7", "stretch:gps=jump,right=bars@0.7", "stretch:gps=jump,left=bars,right=bars@0.7", "stretch:gps=freeze,left=blackout@0.7", "stretch:gps=freeze,right=blackout@0.7", "stretch:gps=freeze,left=blackout,right=blackout@0.7"]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    replay: false
    config:
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
      cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
    scenarios: ["stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1"]
