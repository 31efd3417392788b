# Training seeds 1 and 2 of the many-oval recipe (the many_ovals campaign's `ovals` set, seed 0
# shipped as cpu_ovals), so that whether it may be the default is decided on three training
# seeds: the paper schedule (Table I's four drops) and the six ovals, drive seed 0. Started at
# the end of the 2026-12-16 session; resumable (an interrupted training resumes after its last
# epoch).
#   ebnn-drake campaign --spec docs/results/many_ovals/seeds.yaml --out runs/campaigns/many_ovals_seeds
name: many_ovals_seeds
learner_sets:
  - name: ovals
    seeds: [1, 2]
    dataset: {path: runs/datasets/ovals100, random_track: [8.0, 24.0, 4.0, 9.0, 2.2, 3.6]}
drives:
  - name: paper
    scenarios: [paper]
    seeds: [0, 1, 2]
  - &oval
    name: tight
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
