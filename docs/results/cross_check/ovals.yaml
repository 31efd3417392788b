# The cross-check on ovals the learners never drew (docs/results/many_ovals' five, inside and
# outside the training range), against the same drives without it: a 2-of-3 vote assumes that
# the learners err independently, and on an unseen oval the two camera nets may err together.
# The default learners (cpu_ovals), the default selector with and without cross_check_sigmas
# 3, clean (where a faulted learner is passed over, each other has a single witness and the
# vote flags nothing), drive seed 0, 3 laps. Fixed before any of these drives ran.
#   ebnn-drake campaign --spec docs/results/cross_check/ovals.yaml --out runs/campaigns/cross_check_ovals
name: cross_check_ovals
learner_sets:
  - {name: shipped, models: shipped}
drives:
  - &oval
    name: tight
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    controllers: [ensemble]
    selectors:
      - {density_gate: true, monitors: {enabled: true}}
      - {density_gate: true, monitors: {enabled: true}, cross_check_sigmas: 3.0}
    scenarios: [clean]
    seeds: [0]
    laps: 3
    replay: false
  - {<<: *oval, name: long, config: {track: {straight_length_m: 22.0, radius_m: 8.0}}}
  - {<<: *oval, name: narrow, config: {track: {width_m: 2.4}}}
  - {<<: *oval, name: xtight, config: {track: {straight_length_m: 6.0, radius_m: 3.8}}}
  - {<<: *oval, name: xlong,
     config: {track: {straight_length_m: 30.0, radius_m: 10.0, width_m: 4.0}}}
