# Training seeds 1 and 2 of the many-oval recipe (the many_ovals campaign's `ovals` set, seed 0
# shipped as cpu_ovals), so that whether it may be the default is decided on three training
# seeds: the paper schedule (Table I's four drops) and the six ovals, drive seed 0. Started at
# the end of the 2026-12-16 morning session; resumable (an interrupted training resumes after
# its last epoch).
#   ebnn-drake campaign --spec docs/results/many_ovals/seeds.yaml --out runs/campaigns/many_ovals_seeds
#
# The rule, written (2026-12-16, afternoon) before seed 2 had any result and with seed 1's
# paper drives glimpsed in the morning: the many-oval recipe replaces the default learners if
#  - the paper schedule pooled over training seeds 0-2 x drive seeds 0-2 (group `pooled`, 9
#    drives, as the default learners' `paper` campaign pools its three training seeds): 0 of
#    9 crash and Table I's four drops hold (study.usage_drops on the pooled table);
#  - seeds 1 and 2 on the six ovals: no ensemble drive leaves the track, and every clean drive
#    on an oval inside the training range completes its laps (seed 0: many_ovals campaign);
#  - seed 0 (cpu_ovals, the set that would be the default) kept issue #9's drive criteria in
#    the fault matrix (docs/results/many_ovals/fault_matrix.yaml: it did).
# Seed 0's own Table I (three of four drops) is reported beside the pooled one. The morning's
# rule judged seed 0 alone; this one judges the recipe as the default learners were judged.
name: many_ovals_seeds
learner_sets:
  - name: ovals
    group: pooled
    seeds: [1, 2]
    dataset: {path: runs/datasets/ovals100, random_track: [8.0, 24.0, 4.0, 9.0, 2.2, 3.6]}
  # Training seed 0, shipped: in the pooled paper schedule only (its ovals: many_ovals).
  - {name: ovals_s0, group: pooled, models: shipped/cpu_ovals}
drives:
  - name: paper
    scenarios: [paper]
    seeds: [0, 1, 2]
  - &oval
    name: tight
    learner_sets: [ovals]
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - {<<: *oval, name: long, config: {track: {straight_length_m: 22.0, radius_m: 8.0}}}
  - {<<: *oval, name: narrow, config: {track: {width_m: 2.4}}}
  - {<<: *oval, name: default, config: {}}
  - {<<: *oval, name: xtight, config: {track: {straight_length_m: 6.0, radius_m: 3.8}}}
  - {<<: *oval, name: xlong,
     config: {track: {straight_length_m: 30.0, radius_m: 10.0, width_m: 4.0}}}
