# Learners trained on many ovals, against the shipped ones (the default oval only), on ovals
# neither saw. The shipped learners do not carry to another oval: without the track-departure
# monitor the ensemble left the tight oval in the first turn, and with it most drives there
# stand on the track (docs/results/other_tracks). Here the training data is the study's recipe
# (100 one-lap standing starts, recovery noise, off-line starts) with each episode on its own
# oval, drawn within straights 8-24 m, radius 4-9 m, width 2.2-3.6 m (collect --random-track);
# the GPS net reads the oval as an input (GpsNet, track "input": the track-relative features
# and the curvature ahead, not the position). Settings fixed before any drive:
#  - tight (10 m, 4.5 m), long (22, 8), narrow (the default oval 2.4 m wide) and the default
#    oval: inside the training range, none of them drawn;
#  - xtight (6 m straights, 3.8 m radius) and xlong (30 m, 10 m, 4 m wide): outside it;
#  - each learner alone, 2 clean laps; the ensemble (today's default selector), 3 laps, clean
#    and with the paper's faults for 10 s from lap 1 on the GPS, the left camera, all three;
#  - the paper schedule on the default oval, drive seeds 0-2.
# The trained set replaces the shipped one as the default only if: no ensemble drive here
# leaves the track; every clean ensemble drive on the ovals inside the training range
# completes its laps; the paper schedule: 0 of 3 crash and Table I's four drops hold; and
# then the fault_matrix campaign with it keeps issue #9's drive criteria.
#   ebnn-drake campaign --spec many_ovals --out runs/campaigns/many_ovals
# Results: docs/results/many_ovals/README.md.
name: many_ovals
learner_sets:
  - name: ovals
    seeds: [0]
    dataset: {path: runs/datasets/ovals100, random_track: [8.0, 24.0, 4.0, 9.0, 2.2, 3.6]}
  - {name: shipped, models: shipped/cpu}
drives:
  - &oval
    name: tight
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    controllers: [ensemble]
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    # Drive seeds 1-2 added after the first results (seed 0 alone ran first).
    seeds: [0, 1, 2]
    laps: 3
    replay: false
  - {<<: *oval, name: long, config: {track: {straight_length_m: 22.0, radius_m: 8.0}}}
  - {<<: *oval, name: narrow, config: {track: {width_m: 2.4}}}
  - {<<: *oval, name: default, config: {}}
  - {<<: *oval, name: xtight, config: {track: {straight_length_m: 6.0, radius_m: 3.8}}}
  - {<<: *oval, name: xlong,
     config: {track: {straight_length_m: 30.0, radius_m: 10.0, width_m: 4.0}}}
  - &alone
    name: tight_alone
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    controllers: [gps, left, right]
    scenarios: [clean]
    seeds: [0]
    laps: 2
    replay: false
  - {<<: *alone, name: long_alone, config: {track: {straight_length_m: 22.0, radius_m: 8.0}}}
  - {<<: *alone, name: narrow_alone, config: {track: {width_m: 2.4}}}
  - {<<: *alone, name: default_alone, config: {}}
  - {<<: *alone, name: xtight_alone, config: {track: {straight_length_m: 6.0, radius_m: 3.8}}}
  - {<<: *alone, name: xlong_alone,
     config: {track: {straight_length_m: 30.0, radius_m: 10.0, width_m: 4.0}}}
  - name: paper
    learner_sets: [ovals]
    scenarios: [paper]
    seeds: [0, 1, 2]
