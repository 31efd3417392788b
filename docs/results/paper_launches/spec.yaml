# The paper's experiments on standing-start data (issue #9): all three learners trained on 100
# one-lap episodes, each a standing start anywhere on the lap, up to 0.5 m off the line and
# 0.35 rad turned, half with DART-style recovery noise (collect --laps-per-shard 1
# --start-offset 0.5 0.35), 3 training seeds x the `paper` campaign's drives. The question,
# settings fixed before measuring (the learners' TrainConfig is the default): do learners
# trained this way pass experiments 1-4 (the shipped ones fail experiment 1's right camera
# from rest, 2 of 3 training seeds), and so can they replace the shipped learners?
#   ebnn-drake campaign --spec docs/results/paper_launches/spec.yaml --out runs/campaigns/paper_launches
# The right nets of seeds 0-2 and the left net of seed 0 are the same training tasks (same
# dataset, learner, seed and TrainConfig) as the temporal_context campaign's launches sets:
# their results were copied into this campaign's models/ before its first invocation, so
# they are not trained again (their metrics.json records their settings).
name: paper_launches
learner_sets:
  - name: launches
    group: paper
    seeds: [0, 1, 2]
    dataset: {path: runs/datasets/expert100_launches, laps_per_shard: 1,
              start_offset: [0.5, 0.35]}
drives:
  - {name: paper, controllers: [ensemble], scenarios: [paper], seeds: [0, 1, 2, 3, 4],
     selectors: [{density_gate: false, monitors: {enabled: false}}]}
  - {name: alone_clean, controllers: [gps, left, right], scenarios: [clean], laps: 17,
     seeds: [0]}
  # A crash within 2 laps of the corruption is the paper's expected outcome.
  - {name: alone_corrupted, controllers: [gps, left, right], scenarios: ["{controller}_after_4"],
     laps: 6, seeds: [0, 1, 2]}
