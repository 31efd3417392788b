# The paper schedule, 3 training x 5 drive seeds, at the defaults of 2026-12-25 (the GPS
# monitor's ramp test and gps_return_nearer included): Table I and the crash count once more on
# what ships. No decision pending.
#   ebnn-drake campaign --spec docs/results/defaults_2026-12-25/paper.yaml --out runs/campaigns/defaults_paper
name: defaults_paper
learner_sets:
  - {name: shipped, group: paper, models: shipped}
  - {name: shipped_s1, group: paper, models: shipped/cpu_ovals_s1}
  - {name: shipped_s2, group: paper, models: shipped/cpu_ovals_s2}
drives:
  - name: paper
    learner_sets: [shipped, shipped_s1, shipped_s2]
    controllers: [ensemble]
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0, 1, 2, 3, 4]
    scenarios: [paper]
