# The departures from the paper that the shipped learners use, each switched off in turn.
#   ebnn-drake campaign --spec ablations --out runs/campaigns/ablations
# The baseline is the three shipped training seeds (cpu = seed 0, from `ebnn-drake
# reproduce`; cpu_s1 and cpu_s2, see their provenance.json), all trained on the study's data
# (100 standing starts; a learner set's default dataset). A GPS variant is trained with 3
# seeds and drives beside the shipped cameras; a camera variant (both cameras) with 1 seed
# beside the shipped GPS net. Settings fixed before measuring: nothing here is tuned.
# Sets run in this order: the variants issue #8 asks for first, then the others it suggests
# (wider camera nets, no recovery data, the five-lap episodes; the wider nets cost the most).
name: ablations
learner_sets:
  - {name: baseline_s0, group: baseline, models: shipped/cpu}
  - {name: baseline_s1, group: baseline, models: shipped/cpu_s1}
  - {name: baseline_s2, group: baseline, models: shipped/cpu_s2}
  # The paper's GPS input: the raw state vector, without the track-relative features.
  - {name: gps_raw_state, learners: [gps], models: shipped/cpu, seeds: [0, 1, 2],
     train: {gps_track_features: false}}
  # Concrete Dropout as in the paper: learned p with no floor (shipped: min_p 0.05).
  - {name: gps_learned_p, learners: [gps], models: shipped/cpu, seeds: [0, 1, 2],
     train: {min_p: 0.0}}
  # Plain MC dropout at a fixed p.
  - {name: gps_fixed_p005, learners: [gps], models: shipped/cpu, seeds: [0, 1, 2],
     train: {fixed_p: 0.05}}
  - {name: gps_fixed_p01, learners: [gps], models: shipped/cpu, seeds: [0, 1, 2],
     train: {fixed_p: 0.1}}
  # A bounded log-variance head (the shipped one is unbounded): variance in [1e-6, e^2], i.e.
  # a steering std from 1 mm of the unit range to more than the whole range.
  - {name: gps_bounded_log_var, learners: [gps], models: shipped/cpu, seeds: [0, 1, 2],
     train: {log_var_bounds: [-13.8, 2.0]}}
  - {name: cam_learned_p, learners: [left, right], models: shipped/cpu, seeds: [0],
     train: {min_p: 0.0}}
  # Outside the paper: a deep ensemble of 5 camera nets without dropout (added 2026-12-16,
  # before any of the camera variants had finished: does disagreement between independently
  # trained nets see a corrupted frame where dropout's does not? Issue #9 asks a fault/clean
  # variance ratio of 30).
  - {name: cam_deep_ensemble, learners: [left, right], models: shipped/cpu, seeds: [0],
     train: {ensemble_members: 5}}
  - {name: cam_fixed_p005, learners: [left, right], models: shipped/cpu, seeds: [0],
     train: {fixed_p: 0.05}}
  - {name: cam_fixed_p01, learners: [left, right], models: shipped/cpu, seeds: [0],
     train: {fixed_p: 0.1}}
  - {name: cam_bounded_log_var, learners: [left, right], models: shipped/cpu, seeds: [0],
     train: {log_var_bounds: [-13.8, 2.0]}}
  # Outside the paper: a deep ensemble of 5 heteroscedastic GPS nets without dropout
  # (Lakshminarayanan et al. 2017); n_MC = 10 copies visit each member twice.
  - {name: gps_deep_ensemble, learners: [gps], models: shipped/cpu, seeds: [0, 1, 2],
     train: {ensemble_members: 5}}
  # Wider camera nets, toward the paper's VGG16 (shipped: 1/16 of its channel widths).
  - {name: cam_width_1_8, learners: [left, right], models: shipped/cpu, seeds: [0],
     train: {camera_width: 0.125}}
  # All three learners without the DART-style recovery data (the expert's own line only).
  - name: no_recovery_data
    seeds: [0]
    dataset: {path: runs/datasets/expert100_launches_no_recovery, recovery_std: 0.0}
  # The data before the standing starts: 20 five-lap episodes from rest on the line.
  - name: five_lap_episodes
    seeds: [0]
    dataset: {path: runs/datasets/expert100, laps_per_shard: 5, start_offset: [0.0, 0.0]}
drives:
  # One drive seed per trained set: the spread that matters here is over training seeds.
  # The learners' own uncertainty: without the density gate and the monitors.
  - {name: paper, controllers: [ensemble], scenarios: [paper], seeds: [0],
     selectors: [{density_gate: false, monitors: {enabled: false}}]}
  - name: gps_after_4
    learner_sets: [baseline, gps_raw_state, gps_learned_p, gps_fixed_p005, gps_fixed_p01,
                   gps_bounded_log_var, gps_deep_ensemble, no_recovery_data, five_lap_episodes]
    controllers: [gps]
    scenarios: [gps_after_4]
    laps: 6
    seeds: [0, 1, 2]
  - name: camera_after_4
    learner_sets: [baseline, cam_learned_p, cam_fixed_p005, cam_fixed_p01, cam_bounded_log_var,
                   cam_width_1_8, no_recovery_data, five_lap_episodes, cam_deep_ensemble]
    controllers: [left, right]
    scenarios: ["{controller}_after_4"]
    laps: 6
    seeds: [0, 1, 2]
