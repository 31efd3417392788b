# Issue #9's fault_matrix spec (ebnn_drake/campaigns/fault_matrix.yaml) with the
# LearnerCrossCheck on at 3 sigmas, beside every default (density gate, sensor monitors,
# track-departure monitor, calibrated fail-safe): its grids constant, intermittent, clean and
# mild, 204 drives, without replays. The baseline is the same spec with the cross-check off,
# run on the same machine: docs/results/fault_matrix_ovals (runs/campaigns/fault_matrix_ovals).
# The limit, 3 sigmas, was fixed before these drives from clean ticks only: a trusted
# learner's largest disagreement on the 235 675 ticks with no fault scheduled of
# fault_matrix_ovals' 354 drives is 2.52 (replayed:
#   python -m ebnn_drake.monitor_replay --cross-check 'runs/campaigns/fault_matrix_ovals/drives/*/shipped/*/log.npz' 3.0
# ), and 3 the round number above it.
#   ebnn-drake campaign --spec docs/results/cross_check/spec.yaml --out runs/campaigns/cross_check
name: cross_check
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true}, cross_check_sigmas: 3.0}]
    replay: false
    seeds: [0, 1, 2]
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
    selectors: [{density_gate: true, monitors: {enabled: true}, cross_check_sigmas: 3.0}]
    replay: false
    seeds: [0, 1, 2]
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
  # Clean laps: no clean drive may engage the fail-safe.
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true}, cross_check_sigmas: 3.0}]
    replay: false
    seeds: [0, 1, 2]
    laps: 3
    scenarios: [clean]
  - name: mild
    selectors: [{density_gate: true, monitors: {enabled: true}, cross_check_sigmas: 3.0}]
    replay: false
    seeds: [0, 1, 2]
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
