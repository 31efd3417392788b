# A first look at the sensor-stream monitors: the constant grid's drives that the shipped
# ensemble fails without them or that fault every sensor, drive seed 0, monitors on (same drive
# keys as fault_matrix.yaml's constant_monitors grid).
#   ebnn-drake campaign --spec docs/results/fault_matrix_first_look/monitors.yaml --out runs/campaigns/fault_matrix_monitors
name: fault_matrix
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - name: constant_monitors
    selectors: [{monitors: {enabled: true}}]
    seeds: [0]
    scenarios:
      - stretch:gps=freeze@1
      - stretch:gps=drift@1
      - stretch:left=frozen@1
      - stretch:right=frozen@1
      - stretch:gps=jump,left=bars,right=bars@1
      - stretch:gps=freeze,left=blackout,right=blackout@1
