# Temporal context (issue #9): learners that read their sensor's last two readings
# (TrainConfig.readings: 2, docs/design.md §4) against the paper's one reading, all trained on
# the same standing-start data (collect --random-start --start-offset 0.5 0.35: standing
# starts anywhere on the lap, up to 0.5 m off the line and 0.35 rad turned).
# Questions, settings fixed before measuring:
#  1. does a camera net drive from rest at the start line (3 of 4 one-reading right nets so far
#     left the track in lap 1; one frame does not show the speed, two do)?
#  2. does the ensemble with context see a stale GPS fix or a frozen frame?
#   ebnn-drake campaign --spec temporal_context --out runs/campaigns/temporal_context
# One training seed per set (the two-reading set trains all three learners; the others train
# the learners named and drive beside the shipped ones). Planned at first: two more seeds of
# the two-reading cameras; dropped after the first results, for the launches sets below.
# Results: docs/results/temporal_context/README.md.
name: temporal_context
learner_sets:
  - {name: shipped, models: shipped/cpu_expert100}
  - name: context
    seeds: [0]
    train: {readings: 2}
    dataset: {path: runs/datasets/expert100_offset, laps_per_shard: 5, start_offset: [0.5, 0.35]}
  - name: single_cameras
    learners: [left, right]
    models: shipped/cpu_expert100
    seeds: [0]
    dataset: {path: runs/datasets/expert100_offset, laps_per_shard: 5, start_offset: [0.5, 0.35]}
  # More standing starts: 100 one-lap episodes (100 launches from rest, not 20), the same
  # bounds; added after the first results (the two-reading right net still left the track
  # in lap 1 from rest in 2 of 3 drives, its throttle from rest still the cruise value).
  - name: launches
    learners: [left, right]
    models: shipped/cpu_expert100
    seeds: [0]
    dataset: {path: runs/datasets/expert100_launches, laps_per_shard: 1,
              start_offset: [0.5, 0.35]}
  # Two more training seeds of the one-reading right net on 100 standing starts (the one that
  # failed from rest), pooled with launches_s0 in the report: added last.
  - name: launches_right
    group: launches
    learners: [right]
    models: shipped/cpu_expert100
    seeds: [1, 2]
    dataset: {path: runs/datasets/expert100_launches, laps_per_shard: 1,
              start_offset: [0.5, 0.35]}
  # The one-reading GPS net on the standing-start data (the two-reading one left the track
  # from rest in all 3 drives): which of the two changes did that?
  - name: single_gps
    learners: [gps]
    models: shipped/cpu_expert100
    seeds: [0]
    dataset: {path: runs/datasets/expert100_offset, laps_per_shard: 5, start_offset: [0.5, 0.35]}
  - name: launches_context
    learners: [right]
    models: shipped/cpu_expert100
    seeds: [0]
    train: {readings: 2}
    dataset: {path: runs/datasets/expert100_launches, laps_per_shard: 1,
              start_offset: [0.5, 0.35]}
drives:
  # Experiment 1's start: each learner alone from rest at the start line, 2 clean laps.
  - {name: from_rest, controllers: [gps, left, right], scenarios: [clean], laps: 2,
     seeds: [0, 1, 2], replay: false}
  # Stale readings, each sensor alone and all three (the stop and the restart after it).
  - name: stale
    selectors: [{density_gate: false, monitors: {enabled: false}}]
    learner_sets: [shipped, context]
    scenarios: ["stretch:gps=freeze@1", "stretch:left=frozen@1", "stretch:right=frozen@1",
                "stretch:gps=freeze,left=frozen,right=frozen@1"]
    seeds: [0, 1, 2]
  - {name: paper, learner_sets: [context], scenarios: [paper], seeds: [0],
     selectors: [{density_gate: false, monitors: {enabled: false}}]}
