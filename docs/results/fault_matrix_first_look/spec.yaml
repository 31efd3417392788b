# A first look: the constant grid of fault_matrix.yaml, drive seed 0 only (same drive keys).
#   ebnn-drake campaign --spec docs/results/fault_matrix_first_look/spec.yaml --out runs/campaigns/fault_matrix
# Every fault the project can inject, on each sensor alone, on each pair and on all three,
# constant (p = 1) and intermittent (p = 0.7), at the default severity and (one sensor at a
# time) at the mild end of each severity range: short drives of 3 laps with the faults on
# from 15 s to 25 s (faults.stretch_scenario), the shipped learners, the ensemble with its
# default selector (min variance, calibrated fail-safe).
#   ebnn-drake campaign --spec fault_matrix --out runs/campaigns/fault_matrix
# Development faults (methods are chosen and tuned on these only): GPS jump, freeze, drift;
# camera bars, blackout, blur. Held out (reported, never tuned on): GPS dropout, noise;
# camera frozen, overexposure, noise; and every mild severity.
# Materiality (campaign_metrics.MATERIAL_DEVIATION, docs/design.md §7): a tick counts as
# faulted only where the fault changes the reading by > 4 noise stds (GPS) or a mean of > 2
# gray levels (cameras).
name: fault_matrix
learner_sets:
  - {name: shipped, models: shipped/cpu_expert100}
drives:
  - name: constant
    selectors: [{density_gate: false, monitors: {enabled: false}}]
    seeds: [0]
    scenarios:
      - stretch:gps=jump@1
      - stretch:gps=freeze@1
      - stretch:gps=dropout@1
      - stretch:gps=drift@1
      - stretch:gps=noise@1
      - stretch:left=bars@1
      - stretch:left=blackout@1
      - stretch:left=frozen@1
      - stretch:left=blur@1
      - stretch:left=overexposure@1
      - stretch:left=noise@1
      - stretch:right=bars@1
      - stretch:right=blackout@1
      - stretch:right=frozen@1
      - stretch:right=blur@1
      - stretch:right=overexposure@1
      - stretch:right=noise@1
      - stretch:gps=jump,left=bars@1
      - stretch:gps=jump,right=bars@1
      - stretch:left=bars,right=bars@1
      - stretch:gps=jump,left=bars,right=bars@1
      - stretch:gps=freeze,left=blackout@1
      - stretch:gps=freeze,right=blackout@1
      - stretch:left=blackout,right=blackout@1
      - stretch:gps=freeze,left=blackout,right=blackout@1
