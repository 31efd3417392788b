# Ran as `stop_steering: estimate`, the name of the rule before it became what `track` does
# with the monitors on (the default since this README's verdict); `track` runs the same.
# stop_steering "estimate" for a default, fixed after the screen (spec.yaml) and before any of
# these drives: fault_matrix_release's grids (seeds 0-2, the unseen stop grid; against
# runs/campaigns/frame_travel_matrix, today's defaults on them: the grip brake changes none),
# fault_matrix_unseen5's (against runs/campaigns/fault_matrix_unseen5: not chosen on it) and
# the narrow oval of grip_brake/other_ovals.yaml (against its narrow grid). Rule for making it
# the default: no drive leaves the track, no drive criterion and no detection pair that holds
# without it fails, and paper.yaml (the paper schedule with it) has no crash and Table I's
# four drops as in docs/results/paper_2026-12-24.
#   ebnn-drake campaign --spec docs/results/stop_estimate/matrix.yaml --out runs/campaigns/stop_estimate_matrix
name: stop_estimate_matrix
learner_sets:
  - {name: shipped, models: shipped}
  - {name: s0, group: shipped_cpu, models: shipped/cpu}
  - {name: s1, group: shipped_cpu, models: shipped/cpu_s1}
  - {name: s2, group: shipped_cpu, models: shipped/cpu_s2}
drives:
  - name: constant
    learner_sets: [shipped]
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true}}]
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
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true}}]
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
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    laps: 3
    scenarios: [clean]
  - name: mild
    learner_sets: [shipped]
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true}}]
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
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true}}]
    seeds: [7, 8]
    config:
      track: {straight_length_m: 12.0, radius_m: 5.5, width_m: 2.8}
      gps: {jump_min_offset_m: 0.5, jump_max_offset_m: 3.0, drift_rate_mps: 0.1,
            noise_position_std_m: 0.5, noise_yaw_std_rad: 0.15}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 2.0, noise_std: 20.0}
    scenarios:
      - stretch:gps=jump,left=frozen,right=blur@0.5/8-20
      - stretch:gps=jump,left=frozen,right=blur@1/8-20
  - name: unseen5_constant
    learner_sets: [shipped]
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true}}]
    seeds: [51, 52]
    config:
      track: {straight_length_m: 16.0, radius_m: 5.0, width_m: 2.6}
      gps: {jump_min_offset_m: 0.75, jump_max_offset_m: 2.0, drift_rate_mps: 0.15,
            noise_position_std_m: 0.6, noise_yaw_std_rad: 0.2}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 7, overexposure_gain: 2.5, noise_std: 30.0}
    scenarios:
      - stretch:gps=jump@1/5-15
      - stretch:gps=freeze@1/5-15
      - stretch:gps=dropout@1/5-15
      - stretch:gps=drift@1/5-15
      - stretch:gps=noise@1/5-15
      - stretch:left=bars@1/5-15
      - stretch:left=blackout@1/5-15
      - stretch:left=frozen@1/5-15
      - stretch:left=blur@1/5-15
      - stretch:left=overexposure@1/5-15
      - stretch:left=noise@1/5-15
      - stretch:right=bars@1/5-15
      - stretch:right=blackout@1/5-15
      - stretch:right=frozen@1/5-15
      - stretch:right=blur@1/5-15
      - stretch:right=overexposure@1/5-15
      - stretch:right=noise@1/5-15
      - stretch:gps=dropout,right=noise@1/5-15
      - stretch:left=overexposure,right=blur@1/5-15
      - stretch:gps=drift,left=frozen@1/5-15
      - stretch:gps=freeze,left=blur,right=bars@1/5-15
      - stretch:gps=jump,left=noise,right=frozen@1/5-15
      - stretch:gps=noise,left=frozen,right=blackout@1/5-15
  - name: unseen5_intermittent
    learner_sets: [shipped]
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true}}]
    seeds: [51, 52]
    config:
      track: {straight_length_m: 16.0, radius_m: 5.0, width_m: 2.6}
      gps: {jump_min_offset_m: 0.75, jump_max_offset_m: 2.0, drift_rate_mps: 0.15,
            noise_position_std_m: 0.6, noise_yaw_std_rad: 0.2}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 7, overexposure_gain: 2.5, noise_std: 30.0}
    scenarios:
      - stretch:gps=jump@0.6/5-15
      - stretch:gps=freeze@0.6/5-15
      - stretch:gps=dropout@0.6/5-15
      - stretch:gps=drift@0.6/5-15
      - stretch:gps=noise@0.6/5-15
      - stretch:left=bars@0.6/5-15
      - stretch:left=blackout@0.6/5-15
      - stretch:left=frozen@0.6/5-15
      - stretch:left=blur@0.6/5-15
      - stretch:left=overexposure@0.6/5-15
      - stretch:left=noise@0.6/5-15
      - stretch:right=bars@0.6/5-15
      - stretch:right=blackout@0.6/5-15
      - stretch:right=frozen@0.6/5-15
      - stretch:right=blur@0.6/5-15
      - stretch:right=overexposure@0.6/5-15
      - stretch:right=noise@0.6/5-15
      - stretch:gps=dropout,right=noise@0.6/5-15
      - stretch:left=overexposure,right=blur@0.6/5-15
      - stretch:gps=drift,left=frozen@0.6/5-15
      - stretch:gps=freeze,left=blur,right=bars@0.6/5-15
      - stretch:gps=jump,left=noise,right=frozen@0.6/5-15
      - stretch:gps=noise,left=frozen,right=blackout@0.6/5-15
  - name: unseen5_clean
    learner_sets: [shipped]
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true}}]
    seeds: [51, 52]
    config:
      track: {straight_length_m: 16.0, radius_m: 5.0, width_m: 2.6}
      gps: {jump_min_offset_m: 0.75, jump_max_offset_m: 2.0, drift_rate_mps: 0.15,
            noise_position_std_m: 0.6, noise_yaw_std_rad: 0.2}
      cameras: {bar_thickness_px: 2, blur_kernel_px: 7, overexposure_gain: 2.5, noise_std: 30.0}
    laps: 3
    scenarios: [clean]
  - name: narrow
    learner_sets: [shipped_cpu]
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true}}]
    config: {track: {width_m: 2.4}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
