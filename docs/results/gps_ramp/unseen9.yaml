# A ninth held-out set, fixed on 2026-12-24 before any drive of it, to decide whether
# MonitorConfig.gps_max_ramp_m (the GPS monitor's walk-normalised ramp test, 0.03 m over the
# newest 10 fixes, set from clean logs only: README.md) becomes the default. Each drive twice:
# min_variance0 with the test, min_variance1 without it (the defaults of b3fc829). Drive seeds
# 91-93, an oval none of the other grids drives (15 m straights, 6.8 m radius, 2.6 m wide),
# GPS faults from 6 s to 14 s at p = 1 and p = 0.8, severities none of the other sets used
# (jumps 0.8-3.0 m, drift 0.07 m/s and, in `slow`, 0.035 m/s, GPS noise 0.25 m / 0.08 rad; bars
# 3 px every 10 px, blur 6 px, overexposure 1.8x, pixel noise 15). The test reads the GPS stream
# only: camera-only faults are replayed, not driven (README.md). Rule for the default, fixed
# here: no drive leaves the track; no drive criterion and no detection criterion that holds
# without the test fails with it; the drifts' driven share of material ticks is not higher with
# it; no GPS flag is added on a tick without a GPS fault (here and replayed on every logged
# clean drive and the ovals100 dataset); replayed on the paper schedule's drives, no flag
# changes (else the paper campaign is driven again).
#   ebnn-drake campaign --spec docs/results/gps_ramp/unseen9.yaml --out runs/campaigns/gps_ramp_unseen9
name: gps_ramp_unseen9
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant
    selectors: [{density_gate: true, monitors: {enabled: true, gps_max_ramp_m: 0.03}},
                {density_gate: true, monitors: {enabled: true, gps_max_ramp_m: 0.0}}]
    seeds: [91, 92, 93]
    config:
      track: {straight_length_m: 15.0, radius_m: 6.8, width_m: 2.6}
      gps: {jump_min_offset_m: 0.8, jump_max_offset_m: 3.0, drift_rate_mps: 0.07,
            noise_position_std_m: 0.25, noise_yaw_std_rad: 0.08}
      cameras: {bar_period_px: 10, bar_thickness_px: 3, blur_kernel_px: 6, overexposure_gain: 1.8,
                noise_std: 15.0}
    scenarios:
      - stretch:gps=jump@1/6-14
      - stretch:gps=freeze@1/6-14
      - stretch:gps=dropout@1/6-14
      - stretch:gps=drift@1/6-14
      - stretch:gps=noise@1/6-14
      - stretch:gps=drift,left=overexposure@1/6-14
      - stretch:gps=drift,left=bars,right=blur@1/6-14
      - stretch:gps=noise,left=blur,right=noise@1/6-14
  - name: intermittent
    selectors: [{density_gate: true, monitors: {enabled: true, gps_max_ramp_m: 0.03}},
                {density_gate: true, monitors: {enabled: true, gps_max_ramp_m: 0.0}}]
    seeds: [91, 92, 93]
    config:
      track: {straight_length_m: 15.0, radius_m: 6.8, width_m: 2.6}
      gps: {jump_min_offset_m: 0.8, jump_max_offset_m: 3.0, drift_rate_mps: 0.07,
            noise_position_std_m: 0.25, noise_yaw_std_rad: 0.08}
      cameras: {bar_period_px: 10, bar_thickness_px: 3, blur_kernel_px: 6, overexposure_gain: 1.8,
                noise_std: 15.0}
    scenarios:
      - stretch:gps=jump@0.8/6-14
      - stretch:gps=freeze@0.8/6-14
      - stretch:gps=dropout@0.8/6-14
      - stretch:gps=drift@0.8/6-14
      - stretch:gps=noise@0.8/6-14
      - stretch:gps=drift,left=overexposure@0.8/6-14
      - stretch:gps=drift,left=bars,right=blur@0.8/6-14
      - stretch:gps=noise,left=blur,right=noise@0.8/6-14
  - name: slow
    selectors: [{density_gate: true, monitors: {enabled: true, gps_max_ramp_m: 0.03}},
                {density_gate: true, monitors: {enabled: true, gps_max_ramp_m: 0.0}}]
    seeds: [91, 92, 93]
    config:
      track: {straight_length_m: 15.0, radius_m: 6.8, width_m: 2.6}
      gps: {jump_min_offset_m: 0.8, jump_max_offset_m: 3.0, drift_rate_mps: 0.035,
            noise_position_std_m: 0.25, noise_yaw_std_rad: 0.08}
      cameras: {bar_period_px: 10, bar_thickness_px: 3, blur_kernel_px: 6, overexposure_gain: 1.8,
                noise_std: 15.0}
    scenarios:
      - stretch:gps=drift@1/6-14
  - name: slow_intermittent
    selectors: [{density_gate: true, monitors: {enabled: true, gps_max_ramp_m: 0.03}},
                {density_gate: true, monitors: {enabled: true, gps_max_ramp_m: 0.0}}]
    seeds: [91, 92, 93]
    config:
      track: {straight_length_m: 15.0, radius_m: 6.8, width_m: 2.6}
      gps: {jump_min_offset_m: 0.8, jump_max_offset_m: 3.0, drift_rate_mps: 0.035,
            noise_position_std_m: 0.25, noise_yaw_std_rad: 0.08}
      cameras: {bar_period_px: 10, bar_thickness_px: 3, blur_kernel_px: 6, overexposure_gain: 1.8,
                noise_std: 15.0}
    scenarios:
      - stretch:gps=drift@0.8/6-14
  - name: clean
    selectors: [{density_gate: true, monitors: {enabled: true, gps_max_ramp_m: 0.03}},
                {density_gate: true, monitors: {enabled: true, gps_max_ramp_m: 0.0}}]
    seeds: [91, 92, 93]
    config:
      track: {straight_length_m: 15.0, radius_m: 6.8, width_m: 2.6}
      gps: {jump_min_offset_m: 0.8, jump_max_offset_m: 3.0, drift_rate_mps: 0.07,
            noise_position_std_m: 0.25, noise_yaw_std_rad: 0.08}
      cameras: {bar_period_px: 10, bar_thickness_px: 3, blur_kernel_px: 6, overexposure_gain: 1.8,
                noise_std: 15.0}
    laps: 3
    scenarios:
      - clean
