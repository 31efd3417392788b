# Ran as `stop_steering: estimate`, the name of the rule before it became what `track` does
# with the monitors on (the default since this README's verdict); `track` runs the same.
# The paper schedule (paper_trust's 3 training x 5 drive seeds) with stop_steering "estimate",
# the paper part of matrix.yaml's rule. Fixed before any drive.
#   ebnn-drake campaign --spec docs/results/stop_estimate/paper.yaml --out runs/campaigns/stop_estimate_paper
name: stop_estimate_paper
learner_sets:
  - {name: shipped, group: paper, models: shipped}
  - {name: shipped_s1, group: paper, models: shipped/cpu_ovals_s1}
  - {name: shipped_s2, group: paper, models: shipped/cpu_ovals_s2}
drives:
  - name: paper
    learner_sets: [shipped, shipped_s1, shipped_s2]
    controllers: [ensemble]
    selectors: [{density_gate: true, stop_steering: track, monitors: {enabled: true}}]
    seeds: [0, 1, 2, 3, 4]
    scenarios: [paper]
