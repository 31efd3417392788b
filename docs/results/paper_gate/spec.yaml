# The paper's experiments with spread: the 17-lap schedule (experiment 4) with 3 independently
# trained sets of learners x 5 drive seeds, and each learner alone, clean (experiment 1) and
# with its own sensor corrupted after 4 laps (experiment 2).
#   ebnn-drake campaign --spec paper --out runs/campaigns/paper
name: paper
learner_sets:
  # Training seed 0: the shipped learners (ebnn_drake/weights/cpu/provenance.json), trained
  # with the same settings on the dataset below (its manifest SHA-256 is in provenance.json).
  - {name: shipped, group: paper, models: shipped/cpu}
  # Seeds 1 and 2, trained here on the study's data (a learner set's default dataset: 100
  # expert laps, one-lap episodes, each a standing start at a random place on the lap, off
  # the line and turned, half with DART-style recovery noise; what `ebnn-drake reproduce`
  # collects). Shipped as cpu_s1 and cpu_s2.
  - {name: trained, group: paper, seeds: [1, 2]}
drives:
  - {name: paper, controllers: [ensemble], scenarios: [paper], seeds: [0, 1, 2, 3, 4]}
  - {name: alone_clean, controllers: [gps, left, right], scenarios: [clean], laps: 17,
     seeds: [0]}
  # A crash within 2 laps of the corruption is the paper's expected outcome.
  - {name: alone_corrupted, controllers: [gps, left, right], scenarios: ["{controller}_after_4"],
     laps: 6, seeds: [0, 1, 2]}
