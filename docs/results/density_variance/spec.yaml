# The feature density's out-of-distribution variance in the learner's own variance
# (Config.density_variance, docs/design.md §10), against the MC-dropout variance alone, in
# the loop. Settings fixed before any drive ran.
#   ebnn-drake campaign --spec docs/results/density_variance/spec.yaml --out runs/campaigns/density_variance
# 1. What it adds: the learners' own uncertainty alone (no density gate, no monitors; the
#    paper's min-variance rule with the calibrated fail-safe), the default-oval fault matrix's
#    constant faults and the mild severities, with the term (own_*) and without (own_*_mc).
# 2. Table I with it: the paper schedule on the default's 3 training seeds, with today's
#    default selector (gate and monitors) and with the learners' own uncertainty alone.
# 3. Issue #9's matrix with it and today's default selector, drive seed 0 (the same
#    scenarios as docs/results/many_ovals/fault_matrix.yaml, which ran without it).
# Issue #9's survival criteria are reported per variant (own: the learners' own uncertainty
# with the term; own_mc: without it; unset: today's default). The variants were added while
# the drives ran: they group the report, they change no drive.
name: density_variance
learner_sets:
  - {name: shipped, group: paper, models: shipped}
  - {name: shipped_s1, group: paper, models: shipped/cpu_ovals_s1}
  - {name: shipped_s2, group: paper, models: shipped/cpu_ovals_s2}
drives:
  - name: own_constant
    variant: own
    learner_sets: [shipped]
    selectors: [{density_gate: false, monitors: {enabled: false}}]
    seeds: [0]
    replay: false
    laps: 3
    scenarios: [clean, "stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1", "stretch:left=bars@1", "stretch:left=blackout@1", "stretch:left=frozen@1", "stretch:left=blur@1", "stretch:left=overexposure@1", "stretch:left=noise@1", "stretch:right=bars@1", "stretch:right=blackout@1", "stretch:right=frozen@1", "stretch:right=blur@1", "stretch:right=overexposure@1", "stretch:right=noise@1", "stretch:gps=jump,left=bars@1", "stretch:gps=jump,right=bars@1", "stretch:left=bars,right=bars@1", "stretch:gps=jump,left=bars,right=bars@1", "stretch:gps=freeze,left=blackout@1", "stretch:gps=freeze,right=blackout@1", "stretch:left=blackout,right=blackout@1", "stretch:gps=freeze,left=blackout,right=blackout@1"]
  - name: own_constant_mc
    variant: own_mc
    learner_sets: [shipped]
    selectors: [{density_gate: false, monitors: {enabled: false}}]
    seeds: [0]
    replay: false
    laps: 3
    config: {density_variance: false}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1", "stretch:left=bars@1", "stretch:left=blackout@1", "stretch:left=frozen@1", "stretch:left=blur@1", "stretch:left=overexposure@1", "stretch:left=noise@1", "stretch:right=bars@1", "stretch:right=blackout@1", "stretch:right=frozen@1", "stretch:right=blur@1", "stretch:right=overexposure@1", "stretch:right=noise@1", "stretch:gps=jump,left=bars@1", "stretch:gps=jump,right=bars@1", "stretch:left=bars,right=bars@1", "stretch:gps=jump,left=bars,right=bars@1", "stretch:gps=freeze,left=blackout@1", "stretch:gps=freeze,right=blackout@1", "stretch:left=blackout,right=blackout@1", "stretch:gps=freeze,left=blackout,right=blackout@1"]
  - name: own_mild
    variant: own
    learner_sets: [shipped]
    selectors: [{density_gate: false, monitors: {enabled: false}}]
    seeds: [0]
    replay: false
    config:
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
      cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
    scenarios: ["stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1", "stretch:left=bars@1", "stretch:left=blackout@1", "stretch:left=frozen@1", "stretch:left=blur@1", "stretch:left=overexposure@1", "stretch:left=noise@1", "stretch:right=bars@1", "stretch:right=blackout@1", "stretch:right=frozen@1", "stretch:right=blur@1", "stretch:right=overexposure@1", "stretch:right=noise@1"]
  - name: own_mild_mc
    variant: own_mc
    learner_sets: [shipped]
    selectors: [{density_gate: false, monitors: {enabled: false}}]
    seeds: [0]
    replay: false
    config:
      density_variance: false
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
      cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
    scenarios: ["stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1", "stretch:left=bars@1", "stretch:left=blackout@1", "stretch:left=frozen@1", "stretch:left=blur@1", "stretch:left=overexposure@1", "stretch:left=noise@1", "stretch:right=bars@1", "stretch:right=blackout@1", "stretch:right=frozen@1", "stretch:right=blur@1", "stretch:right=overexposure@1", "stretch:right=noise@1"]
  - {name: paper, learner_sets: [paper], controllers: [ensemble], scenarios: [paper], seeds: [0, 1]}
  - {name: paper_own, variant: own, learner_sets: [paper], controllers: [ensemble], scenarios: [paper], seeds: [0],
     selectors: [{density_gate: false, monitors: {enabled: false}}]}
  - {name: paper_own_mc, variant: own_mc, learner_sets: [paper], controllers: [ensemble], scenarios: [paper], seeds: [0],
     selectors: [{density_gate: false, monitors: {enabled: false}}], config: {density_variance: false}}
  - name: constant
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0]
    replay: false
    scenarios: ["stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1", "stretch:left=bars@1", "stretch:left=blackout@1", "stretch:left=frozen@1", "stretch:left=blur@1", "stretch:left=overexposure@1", "stretch:left=noise@1", "stretch:right=bars@1", "stretch:right=blackout@1", "stretch:right=frozen@1", "stretch:right=blur@1", "stretch:right=overexposure@1", "stretch:right=noise@1", "stretch:gps=jump,left=bars@1", "stretch:gps=jump,right=bars@1", "stretch:left=bars,right=bars@1", "stretch:gps=jump,left=bars,right=bars@1", "stretch:gps=freeze,left=blackout@1", "stretch:gps=freeze,right=blackout@1", "stretch:left=blackout,right=blackout@1", "stretch:gps=freeze,left=blackout,right=blackout@1"]
  - name: intermittent
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0]
    replay: false
    scenarios: ["stretch:gps=jump@0.7", "stretch:gps=freeze@0.7", "stretch:gps=dropout@0.7", "stretch:gps=drift@0.7", "stretch:gps=noise@0.7", "stretch:left=bars@0.7", "stretch:left=blackout@0.7", "stretch:left=frozen@0.7", "stretch:left=blur@0.7", "stretch:left=overexposure@0.7", "stretch:left=noise@0.7", "stretch:right=bars@0.7", "stretch:right=blackout@0.7", "stretch:right=frozen@0.7", "stretch:right=blur@0.7", "stretch:right=overexposure@0.7", "stretch:right=noise@0.7", "stretch:gps=jump,left=bars@0.7", "stretch:gps=jump,right=bars@0.7", "stretch:left=bars,right=bars@0.7", "stretch:gps=jump,left=bars,right=bars@0.7", "stretch:gps=freeze,left=blackout@0.7", "stretch:gps=freeze,right=blackout@0.7", "stretch:left=blackout,right=blackout@0.7", "stretch:gps=freeze,left=blackout,right=blackout@0.7"]
  - name: clean
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0]
    replay: false
    laps: 3
    scenarios: [clean]
  - name: mild
    learner_sets: [shipped]
    selectors: [{density_gate: true, monitors: {enabled: true}}]
    seeds: [0]
    replay: false
    config:
      gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
            noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
      cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
    scenarios: ["stretch:gps=jump@1", "stretch:gps=freeze@1", "stretch:gps=dropout@1", "stretch:gps=drift@1", "stretch:gps=noise@1", "stretch:left=bars@1", "stretch:left=blackout@1", "stretch:left=frozen@1", "stretch:left=blur@1", "stretch:left=overexposure@1", "stretch:left=noise@1", "stretch:right=bars@1", "stretch:right=blackout@1", "stretch:right=frozen@1", "stretch:right=blur@1", "stretch:right=overexposure@1", "stretch:right=noise@1"]
