# ovals.yaml extended before it ran: the three shipped training seeds of the default learners
# (cpu_ovals, cpu_ovals_s1, cpu_ovals_s2) and drive seeds 0-2, to decide the cross-check's
# default on more than one drive per oval (the note of 2026-12-21 evening). The same five ovals,
# selectors and laps as ovals.yaml; fixed before any of these drives ran.
#   ebnn-drake campaign --spec docs/results/cross_check/ovals_seeds.yaml --out runs/campaigns/cross_check_ovals_seeds
name: cross_check_ovals_seeds
learner_sets:
  - {name: s0, models: shipped/cpu_ovals}
  - {name: s1, models: shipped/cpu_ovals_s1}
  - {name: s2, models: shipped/cpu_ovals_s2}
drives:
  - &oval
    name: tight
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    controllers: [ensemble]
    selectors:
      - {density_gate: true, monitors: {enabled: true}}
      - {density_gate: true, monitors: {enabled: true}, cross_check_sigmas: 3.0}
    scenarios: [clean]
    seeds: [0, 1, 2]
    laps: 3
    replay: false
  - {<<: *oval, name: long, config: {track: {straight_length_m: 22.0, radius_m: 8.0}}}
  - {<<: *oval, name: narrow, config: {track: {width_m: 2.4}}}
  - {<<: *oval, name: xtight, config: {track: {straight_length_m: 6.0, radius_m: 3.8}}}
  - {<<: *oval, name: xlong,
     config: {track: {straight_length_m: 30.0, radius_m: 10.0, width_m: 4.0}}}
