# A tenth held-out set, fixed on 2026-12-24 before any drive of it, to decide whether
# MonitorConfig.gps_return_nearer (a returning run's first fix must be nearer the carried state
# than the fix it broke off from; found on unseen9's slow intermittent drift, which is no longer
# held out for it: README.md) becomes the default. Each drive twice: min_variance0 with the rule,
# min_variance1 without it (both with the ramp test, the default since unseen9). The rule reads the
# GPS stream only, and acts only where a suspect stream breaks off, so the set is GPS faults,
# most of them intermittent (where runs break off and return), and two combinations. Drive seeds
# 101-103, an oval none of the other grids drives (17 m straights, 5.8 m radius, 2.9 m wide),
# faults from 4 s to 13 s, severities none of the other sets used (jumps 0.4-2.6 m, drift 0.045
# m/s and, in `slow`, 0.025 m/s, GPS noise 0.3 m / 0.09 rad). Rule for the default, fixed here: no
# drive leaves the track; no drive criterion and no detection criterion that holds without the
# rule fails with it; no GPS fault's driven share of material ticks is higher with it; no GPS flag
# is added on a tick without a GPS fault (the campaigns' and every replayed clean drive's).
#   ebnn-drake campaign --spec docs/results/gps_ramp/unseen10.yaml --out runs/campaigns/gps_ramp_unseen10
name: gps_ramp_unseen10
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true, gps_return_nearer: true}},
                {density_gate: true, monitors: {enabled: true, gps_return_nearer: false}}]
    seeds: [101, 102, 103]
    config:
      track: {straight_length_m: 17.0, radius_m: 5.8, width_m: 2.9}
      gps: {jump_min_offset_m: 0.4, jump_max_offset_m: 2.6, drift_rate_mps: 0.045,
            noise_position_std_m: 0.3, noise_yaw_std_rad: 0.09}
      cameras: {bar_period_px: 7, bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 1.7,
                noise_std: 18.0}
    scenarios:
      - stretch:gps=jump@0.6/4-13
      - stretch:gps=freeze@0.6/4-13
      - stretch:gps=dropout@0.6/4-13
      - stretch:gps=drift@0.6/4-13
      - stretch:gps=noise@0.6/4-13
      - stretch:gps=jump@0.9/4-13
      - stretch:gps=drift@0.9/4-13
      - stretch:gps=noise@0.9/4-13
      - stretch:gps=drift,left=blackout@0.9/4-13
      - stretch:gps=noise,right=frozen@0.6/4-13
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true, gps_return_nearer: true}},
                {density_gate: true, monitors: {enabled: true, gps_return_nearer: false}}]
    seeds: [101, 102, 103]
    config:
      track: {straight_length_m: 17.0, radius_m: 5.8, width_m: 2.9}
      gps: {jump_min_offset_m: 0.4, jump_max_offset_m: 2.6, drift_rate_mps: 0.045,
            noise_position_std_m: 0.3, noise_yaw_std_rad: 0.09}
      cameras: {bar_period_px: 7, bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 1.7,
                noise_std: 18.0}
    scenarios:
      - stretch:gps=jump@1/4-13
      - stretch:gps=drift@1/4-13
      - stretch:gps=noise@1/4-13
  - name: slow
    selectors: [{density_gate: true, monitors: {enabled: true, gps_return_nearer: true}},
                {density_gate: true, monitors: {enabled: true, gps_return_nearer: false}}]
    seeds: [101, 102, 103]
    config:
      track: {straight_length_m: 17.0, radius_m: 5.8, width_m: 2.9}
      gps: {jump_min_offset_m: 0.4, jump_max_offset_m: 2.6, drift_rate_mps: 0.025,
            noise_position_std_m: 0.3, noise_yaw_std_rad: 0.09}
      cameras: {bar_period_px: 7, bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 1.7,
                noise_std: 18.0}
    scenarios:
      - stretch:gps=drift@0.7/4-13
      - stretch:gps=drift@0.9/4-13
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true, gps_return_nearer: true}},
                {density_gate: true, monitors: {enabled: true, gps_return_nearer: false}}]
    seeds: [101, 102, 103]
    config:
      track: {straight_length_m: 17.0, radius_m: 5.8, width_m: 2.9}
      gps: {jump_min_offset_m: 0.4, jump_max_offset_m: 2.6, drift_rate_mps: 0.045,
            noise_position_std_m: 0.3, noise_yaw_std_rad: 0.09}
      cameras: {bar_period_px: 7, bar_thickness_px: 2, blur_kernel_px: 5, overexposure_gain: 1.7,
                noise_std: 18.0}
    laps: 3
    scenarios:
      - clean
