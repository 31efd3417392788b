# The shipped learners (trained on the default oval only: 15 m straights, 6 m radius, 3 m
# wide) on ovals they never saw: tighter turns (10 m straights, 4.5 m radius), a longer and
# wider-radius oval (22 m, 8 m) and the default oval narrowed to 2.4 m (the expert on each for
# reference: `ebnn-drake drive --controller expert --config <track>.yaml`, README.md); the ensemble with today's default selector (its thresholds and densities
# calibrated on the default oval), clean and with the paper's faults on one, two and three
# sensors for 10 s. A measurement of how far the learners generalise, not a tuning target.
#   ebnn-drake campaign --spec docs/results/other_tracks/spec.yaml --out runs/campaigns/other_tracks
name: other_tracks
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
# <track>: the default selector but density_gate_gps: false (the GPS net passed over for its
# monitor's flag alone, as docs/results/restart_gps_gate tried); <track>_gate_gps: the default
# (the density gate on the GPS net too); <track>_departure: the default with the
# TrackDepartureMonitor (departure_fraction 0.4, fixed from the default oval's logs before
# this grid ran, docs/design.md §6).
  - name: tight
    selectors: [{density_gate_gps: false}]
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: long
    selectors: [{density_gate_gps: false}]
    config: {track: {straight_length_m: 22.0, radius_m: 8.0}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: narrow
    selectors: [{density_gate_gps: false}]
    config: {track: {width_m: 2.4}}
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: tight_gate_gps
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    selectors: [{density_gate_gps: true}]
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: long_gate_gps
    config: {track: {straight_length_m: 22.0, radius_m: 8.0}}
    selectors: [{density_gate_gps: true}]
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: narrow_gate_gps
    config: {track: {width_m: 2.4}}
    selectors: [{density_gate_gps: true}]
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: tight_departure
    config: {track: {straight_length_m: 10.0, radius_m: 4.5}}
    selectors: [{monitors: {departure_fraction: 0.4}}]
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: long_departure
    config: {track: {straight_length_m: 22.0, radius_m: 8.0}}
    selectors: [{monitors: {departure_fraction: 0.4}}]
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
  - name: narrow_departure
    config: {track: {width_m: 2.4}}
    selectors: [{monitors: {departure_fraction: 0.4}}]
    scenarios: [clean, "stretch:gps=jump@1", "stretch:left=bars@1",
                "stretch:gps=jump,left=bars,right=bars@1"]
    seeds: [0]
    laps: 3
    replay: false
