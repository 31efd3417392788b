# docs/results/frame_travel/paper.yaml's drives with MonitorConfig.frame_flag_repeats on, fixed after the screen (spec.yaml)
# passed its rule and before any of these drives; against the same drives at the defaults
# (runs/campaigns/stop_estimate_matrix's release grids for the matrix, runs/campaigns/final_paper
# for the paper schedule). Rule for a default, with fault_matrix_unseen7 (held out for it): no
# drive leaves the track, no drive criterion and no detection pair that holds without it fails, no
# frame flag on a camera tick without a camera fault, the paper schedule without a crash and
# with Table I's four drops.
#   ebnn-drake campaign --spec docs/results/frame_repeat/paper.yaml --out runs/campaigns/frame_repeat_paper
name: frame_repeat_paper
learner_sets:
  - {name: shipped, group: paper, models: shipped}
  - {name: shipped_s1, group: paper, models: shipped/cpu_ovals_s1}
  - {name: shipped_s2, group: paper, models: shipped/cpu_ovals_s2}
drives:
  - name: paper
    learner_sets: [shipped, shipped_s1, shipped_s2]
    controllers: [ensemble]
    selectors: [{density_gate: true, monitors: {enabled: true, frame_flag_repeats: true, frame_min_travel_m: 0.025}}]
    seeds: [0, 1, 2, 3, 4]
    scenarios: [paper]
