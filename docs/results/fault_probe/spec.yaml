# Faults where the fault matrix does not put them: from the standing start (0-10 s, before
# the GPS monitor has passed a fix of a moving car and before the car has its speed), every
# fault type on its sensor alone and the paper's faults on all three; and a 2.5 s window over
# the entry of lap 3's first turn (31-33.5 s; a clean drive enters it at 32.1 s). The shipped
# learners, today's default selector, training seed 0, drive seed 0. Not a tuning target: a
# probe of what the fault matrix does not cover.
#   ebnn-drake campaign --spec docs/results/fault_probe/spec.yaml --out runs/campaigns/fault_probe
name: fault_probe
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
drives:
  - name: from_start
    scenarios: ["stretch:gps=jump/0-10", "stretch:gps=freeze/0-10", "stretch:gps=dropout/0-10",
                "stretch:gps=drift/0-10", "stretch:gps=noise/0-10",
                "stretch:left=bars/0-10", "stretch:left=blackout/0-10",
                "stretch:left=frozen/0-10", "stretch:left=blur/0-10",
                "stretch:left=overexposure/0-10", "stretch:left=noise/0-10",
                "stretch:gps=jump,left=bars,right=bars/0-10",
                "stretch:gps=jump,left=bars,right=bars@0.7/0-10"]
    seeds: [0]
    laps: 2
    replay: false
  - name: turn_entry
    scenarios: ["stretch:gps=freeze/31-33.5", "stretch:gps=drift/31-33.5",
                "stretch:right=blackout/31-33.5", "stretch:right=frozen/31-33.5",
                "stretch:gps=freeze,left=blackout,right=blackout/31-33.5",
                "stretch:gps=freeze,left=blackout,right=blackout@0.7/31-33.5"]
    seeds: [0]
    laps: 3
    replay: false
