# MonitorConfig.departure_grip_action = "brake": a car too fast for a turn ahead brakes with the
# stop's throttle while the learner the selector chose steers on, instead of the fail-safe stop
# (Stanley's steering on the dead-reckoned state). Why: on fault_matrix_unseen3's 4.5 m turns
# the camera nets overspeed (5.9-7.4 m/s against a grip limit of 5.8) and the grip check's stops
# put 6 clean-sensor drives over issue #9's 2 % of ticks in the fail-safe; a speed limit is not
# a distrust of the learner. Chosen on those drives (so unseen3 is not held out for it); fixed
# before any drive of it. Grids: every grid of fault_matrix_unseen3 (against
# runs/campaigns/fault_matrix_unseen3_timing, at 2b9d727) and of fault_matrix_release (against
# docs/results/fault_matrix_release, 2b9d727), both with the setting; the paper schedule with it
# is paper.yaml. Rule for making it the default, fixed now: no drive leaves the track, no drive
# criterion and no detection pair that holds without it fails, the paper schedule has no crash
# and Table I's four drops as in docs/results/paper_2026-12-24, and on unseen3 no drive goes
# wider than with the stop (0.68 m off the line at most while the check acted).
# Added before any drive, the ovals the grip check was made for (docs/results/departure_grip):
# the drive it saved (shipped/cpu on the default oval narrowed to 2.4 m, GPS jumped), and the
# shipped learners on that narrow oval and on a tight one (10 m straights, 4.5 m turns), each
# with the brake (grids narrow_cpu, narrow, tight) and with the stop (stop_<grid>, variant
# "stop": their own criteria), the same rule between them.
#   ebnn-drake campaign --spec docs/results/grip_brake/spec.yaml --out runs/campaigns/grip_brake
name: grip_brake
learner_sets:
  - {name: shipped, models: shipped}
  - {name: s0, group: shipped_cpu, models: shipped/cpu}
drives:
  - name: narrow_cpu
    learner_sets: [s0]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    config: {track: {width_m: 2.4}}
    scenarios: ["stretch:gps=jump@1"]
    seeds: [0]
    laps: 3
  - name: stop_narrow_cpu
    variant: stop
    learner_sets: [s0]
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    config: {track: {width_m: 2.4}}
    scenarios: ["stretch:gps=jump@1"]
    seeds: [0]
    laps: 3
  - name: narrow
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    config: {track: {width_m: 2.4}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
  - name: stop_narrow
    variant: stop
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    config: {track: {width_m: 2.4}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
  - name: tight
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
  - name: stop_tight
    variant: stop
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
  - name: unseen3_constant
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    seeds: [31, 32]
    config:
      track: {straight_length_m: 22.0, radius_m: 4.5, width_m: 3.2}
      gps: {jump_min_offset_m: 1.0, jump_max_offset_m: 2.5, drift_rate_mps: 0.08,
            noise_position_std_m: 0.4, noise_yaw_std_rad: 0.12}
      cameras: {bar_thickness_px: 3, blur_kernel_px: 5, overexposure_gain: 1.8, noise_std: 15.0}
    scenarios:
      - stretch:gps=jump@1/6-16
      - stretch:gps=freeze@1/6-16
      - stretch:gps=dropout@1/6-16
      - stretch:gps=drift@1/6-16
      - stretch:gps=noise@1/6-16
      - stretch:left=bars@1/6-16
      - stretch:left=blackout@1/6-16
      - stretch:left=frozen@1/6-16
      - stretch:left=blur@1/6-16
      - stretch:left=overexposure@1/6-16
      - stretch:left=noise@1/6-16
      - stretch:right=bars@1/6-16
      - stretch:right=blackout@1/6-16
      - stretch:right=frozen@1/6-16
      - stretch:right=blur@1/6-16
      - stretch:right=overexposure@1/6-16
      - stretch:right=noise@1/6-16
      - stretch:gps=noise,left=blur@1/6-16
      - stretch:gps=jump,right=frozen@1/6-16
      - stretch:left=frozen,right=bars@1/6-16
      - stretch:gps=dropout,left=overexposure,right=frozen@1/6-16
      - stretch:gps=noise,left=noise,right=blackout@1/6-16
      - stretch:gps=drift,left=bars,right=noise@1/6-16
  - name: unseen3_intermittent
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    seeds: [31, 32]
    config:
      track: {straight_length_m: 22.0, radius_m: 4.5, width_m: 3.2}
      gps: {jump_min_offset_m: 1.0, jump_max_offset_m: 2.5, drift_rate_mps: 0.08,
            noise_position_std_m: 0.4, noise_yaw_std_rad: 0.12}
      cameras: {bar_thickness_px: 3, blur_kernel_px: 5, overexposure_gain: 1.8, noise_std: 15.0}
    scenarios:
      - stretch:gps=jump@0.5/6-16
      - stretch:gps=freeze@0.5/6-16
      - stretch:gps=dropout@0.5/6-16
      - stretch:gps=drift@0.5/6-16
      - stretch:gps=noise@0.5/6-16
      - stretch:left=bars@0.5/6-16
      - stretch:left=blackout@0.5/6-16
      - stretch:left=frozen@0.5/6-16
      - stretch:left=blur@0.5/6-16
      - stretch:left=overexposure@0.5/6-16
      - stretch:left=noise@0.5/6-16
      - stretch:right=bars@0.5/6-16
      - stretch:right=blackout@0.5/6-16
      - stretch:right=frozen@0.5/6-16
      - stretch:right=blur@0.5/6-16
      - stretch:right=overexposure@0.5/6-16
      - stretch:right=noise@0.5/6-16
      - stretch:gps=noise,left=blur@0.5/6-16
      - stretch:gps=jump,right=frozen@0.5/6-16
      - stretch:left=frozen,right=bars@0.5/6-16
      - stretch:gps=dropout,left=overexposure,right=frozen@0.5/6-16
      - stretch:gps=noise,left=noise,right=blackout@0.5/6-16
      - stretch:gps=drift,left=bars,right=noise@0.5/6-16
  - name: unseen3_clean
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    seeds: [31, 32]
    config:
      track: {straight_length_m: 22.0, radius_m: 4.5, width_m: 3.2}
      gps: {jump_min_offset_m: 1.0, jump_max_offset_m: 2.5, drift_rate_mps: 0.08,
            noise_position_std_m: 0.4, noise_yaw_std_rad: 0.12}
      cameras: {bar_thickness_px: 3, blur_kernel_px: 5, overexposure_gain: 1.8, noise_std: 15.0}
    laps: 3
    scenarios: [clean]
  - name: constant
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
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
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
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
  - name: clean
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    seeds: [0, 1, 2]
    laps: 3
    scenarios: [clean]
  - name: mild
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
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
  # The unseen condition whose fail-safe stop, 0.63 m off a 2.8 m track's line, stood for
  # the rest of the drive under the rule before departure_needs_outward.
  - name: unseen_stop
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    seeds: [7, 8]
    config:
      track: {straight_length_m: 12.0, radius_m: 5.5, width_m: 2.8}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 3.0, drift_rate_mps: 0.1,
            noise_position_std_m: 0.5, noise_yaw_std_rad: 0.15}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 2.0, noise_std: 20.0}
    scenarios:
      - stretch:gps=jump,left=frozen,right=blur@0.5/8-20
      - stretch:gps=jump,left=frozen,right=blur@1/8-20
