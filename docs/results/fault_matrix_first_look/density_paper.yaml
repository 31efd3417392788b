# Table I measured again with what the fault work adopts: the paper's 17-lap schedule, the
# shipped learners, the ensemble with the feature-density gate and the sensor monitors (and
# the calibrated fail-safe, on by default), drive seeds 0-2.
#   ebnn-drake campaign --spec docs/results/fault_matrix_first_look/density_paper.yaml --out runs/campaigns/density_paper
name: density_paper
learner_sets:
  - {name: shipped, models: shipped/cpu_expert100}
drives:
  - name: paper_density_monitors
    controllers: [ensemble]
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    scenarios: [paper]
    seeds: [0, 1, 2]
