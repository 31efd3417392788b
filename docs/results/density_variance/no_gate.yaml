# Does the density gate still add anything once the density is in the learners' variance?
# Today's default selector without the gate (the monitors and the departure monitor on, the
# density term on), the default-oval matrix's constant faults, clean laps and mild
# severities, drive seeds 0-2 (1-2 added after seed 0's results), the intermittent faults
# with seed 0: compare with the density_variance spec's constant/clean/mild
# grids (the same drives with the gate). Settings fixed before it ran.
#   ebnn-drake campaign --spec docs/results/density_variance/no_gate.yaml --out runs/campaigns/density_variance_no_gate
name: density_variance_no_gate
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: false, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    replay: false
    scenarios: ["stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1", "stretch:left=bars@1", "stretch:left=blackout@1", "stretch:left=frozen@1", "stretch:left=blur@1", "stretch:left=overexposure@1", "stretch:left=noise@1", "stretch:right=bars@1", "stretch:right=blackout@1", "stretch:right=frozen@1", "stretch:right=blur@1", "stretch:right=overexposure@1", "stretch:right=noise@1", "stretch:gps=jump,left=bars@1", "stretch:gps=jump,right=bars@1", "stretch:left=bars,right=bars@1", "stretch:gps=jump,left=bars,right=bars@1", "stretch:gps=freeze,left=blackout@1", "stretch:gps=freeze,right=blackout@1", "stretch:left=blackout,right=blackout@1", "stretch:gps=freeze,left=blackout,right=blackout@1"]
  - name: clean
    selectors: [{density_gate: false, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    replay: false
    laps: 3
    scenarios: [clean]
  - name: mild
    selectors: [{density_gate: false, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    replay: false
    config:
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
      cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
    scenarios: ["stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1", "stretch:left=bars@1", "stretch:left=blackout@1", "stretch:left=frozen@1", "stretch:left=blur@1", "stretch:left=overexposure@1", "stretch:left=noise@1", "stretch:right=bars@1", "stretch:right=blackout@1", "stretch:right=frozen@1", "stretch:right=blur@1", "stretch:right=overexposure@1", "stretch:right=noise@1"]
  # Added after seed 0's results (drive seeds 1-2 above, and this grid), to decide whether the
  # gate can be retired; no setting changed. Its drive seeds 1-2 added after seed 0's results
  # (2026-12-16 evening), for the same decision.
  - name: intermittent
    selectors: [{density_gate: false, monitors: {enabled: true}}]
    seeds: [0, 1, 2]
    replay: false
    scenarios: ["stretch:gps=jump@0.7", "stretch:gps=freeze@0.7", "stretch:gps=dropout@0.7", "stretch:gps=drift@0.7", "stretch:gps=noise@0.7", "stretch:left=bars@0.7", "stretch:left=blackout@0.7", "stretch:left=frozen@0.7", "stretch:left=blur@0.7", "stretch:left=overexposure@0.7", "stretch:left=noise@0.7", "stretch:right=bars@0.7", "stretch:right=blackout@0.7", "stretch:right=frozen@0.7", "stretch:right=blur@0.7", "stretch:right=overexposure@0.7", "stretch:right=noise@0.7", "stretch:gps=jump,left=bars@0.7", "stretch:gps=jump,right=bars@0.7", "stretch:left=bars,right=bars@0.7", "stretch:gps=jump,left=bars,right=bars@0.7", "stretch:gps=freeze,left=blackout@0.7", "stretch:gps=freeze,right=blackout@0.7", "stretch:left=blackout,right=blackout@0.7", "stretch:gps=freeze,left=blackout,right=blackout@0.7"]
