# The paper's experiments with spread, on the default learners: the 17-lap schedule
# (experiment 4) with their 3 training seeds x 5 drive seeds, and each learner alone, clean
# (experiment 1) and with its own sensor corrupted after 4 laps (experiment 2).
#   ebnn-drake campaign --spec paper --out runs/campaigns/paper
# The same on the learners trained on the default oval alone (cpu, cpu_s1, cpu_s2; the
# default before cpu_ovals): docs/results/paper_gps_return/spec.yaml.
name: paper
learner_sets:
  # Training seeds 0, 1, 2 of the many-oval recipe (docs/results/many_ovals; each set's
  # provenance.json names the campaign that trained it and its dataset's manifest SHA-256).
  - {name: shipped, group: paper, models: shipped}
  - {name: shipped_s1, group: paper, models: shipped/cpu_ovals_s1}
  - {name: shipped_s2, group: paper, models: shipped/cpu_ovals_s2}
drives:
  - {name: paper, controllers: [ensemble], scenarios: [paper], seeds: [0, 1, 2, 3, 4]}
  - {name: alone_clean, controllers: [gps, left, right], scenarios: [clean], laps: 17,
     seeds: [0]}
  # A crash within 2 laps of the corruption is the paper's expected outcome.
  - {name: alone_corrupted, controllers: [gps, left, right], scenarios: ["{controller}_after_4"],
     laps: 6, seeds: [0, 1, 2]}
