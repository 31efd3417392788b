# A first look at the sensor-stream monitors: fault_matrix.yaml's constant grid with the
# monitors on, drive seed 0 only (the drive keys of its constant_monitors grid).
#   ebnn-drake campaign --spec docs/results/fault_matrix_first_look/monitors.yaml --out runs/campaigns/fault_matrix_monitors
name: fault_matrix
learner_sets:
  - {name: shipped, models: shipped/cpu_expert100}
drives:
  - name: constant_monitors
    selectors: [{density_gate: false, monitors: {enabled: true}}]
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
