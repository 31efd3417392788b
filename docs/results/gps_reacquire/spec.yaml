# A returning GPS stream passed again only after three fixes in a row (monitors:
# {gps_reacquire_ticks: 3}; the default is 2) on every grid of the fault matrix with a GPS
# fault (docs/results/fault_matrix_2026-12-22: constant, intermittent at p = 0.7, mild; the
# GPS alone, with a camera, all three), its clean drives, and the paper schedule (3 training
# x 5 drive seeds): the same learners, seeds and selector as fault_matrix_2026-12-22 and
# paper_2026-12-21, this one setting changed. Why (docs/results/gps_reacquire/README.md):
# each fix a returning run needs multiplies the chance that faulty fixes form one by the
# chance that a faulty fix agrees with the one before, a few per cent for noise near the
# limits; the cost is one more suspect tick at the end of every fault. Fixed before any of
# these drives ran; adopted as the default only if every drive criterion holds, no GPS
# development condition's detection criterion that held fails, and Table I's four drops hold.
#   ebnn-drake campaign --spec docs/results/gps_reacquire/spec.yaml --out runs/campaigns/gps_reacquire
name: gps_reacquire
learner_sets:
  - {name: shipped, group: paper, models: shipped}
  - {name: shipped_s1, group: paper, models: shipped/cpu_ovals_s1}
  - {name: shipped_s2, group: paper, models: shipped/cpu_ovals_s2}
drives:
  - &gps
    name: constant
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true, gps_reacquire_ticks: 3}}]
    seeds: [0, 1, 2]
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
  - <<: *gps
    name: intermittent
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
  - <<: *gps
    name: clean
    laps: 3
    scenarios: [clean]
  - <<: *gps
    name: mild
    config:
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
    scenarios:
      - stretch:gps=jump@1
      - stretch:gps=freeze@1
      - stretch:gps=dropout@1
      - stretch:gps=drift@1
      - stretch:gps=noise@1
  - <<: *gps
    name: paper
    learner_sets: [shipped, shipped_s1, shipped_s2]
    controllers: [ensemble]
    seeds: [0, 1, 2, 3, 4]
    scenarios: [paper]
