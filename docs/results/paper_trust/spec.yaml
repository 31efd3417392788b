# The paper schedule (3 training seeds x 5 drive seeds, the ensemble) with the three rules of
# docs/results/fault_matrix_unseen (frame_stale_until_change, fail_safe_trust_s,
# departure_needs_outward); against docs/results/gps_reacquire's paper drives (the rules
# before). Fixed before any drive ran; the rule for keeping them: no crash and Table I's
# drops as there.
#   ebnn-drake campaign --spec docs/results/paper_trust/spec.yaml --out runs/campaigns/paper_trust
name: paper_trust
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
