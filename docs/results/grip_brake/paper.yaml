# The paper schedule (paper_trust's 3 training x 5 drive seeds) with
# MonitorConfig.departure_grip_action = "brake", the paper part of spec.yaml's rule: no crash and
# Table I's four drops as in docs/results/paper_2026-12-24. Fixed before any drive.
#   ebnn-drake campaign --spec docs/results/grip_brake/paper.yaml --out runs/campaigns/grip_brake_paper
name: grip_brake_paper
learner_sets:
  - {name: shipped, group: paper, models: shipped}
  - {name: shipped_s1, group: paper, models: shipped/cpu_ovals_s1}
  - {name: shipped_s2, group: paper, models: shipped/cpu_ovals_s2}
drives:
  - name: paper
    learner_sets: [shipped, shipped_s1, shipped_s2]
    controllers: [ensemble]
    selectors: [{density_gate: true, monitors: {enabled: true, departure_grip_action: brake}}]
    seeds: [0, 1, 2, 3, 4]
    scenarios: [paper]
