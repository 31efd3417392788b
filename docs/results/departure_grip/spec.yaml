# The departure monitor's grip check (monitors.departure_grip_fraction 0.8, fixed before this
# ran; docs/design.md §6) on the one drive of docs/results/other_tracks that left the track with
# the departure monitor: the default oval narrowed to 2.4 m, GPS jumped for 10 s, training
# seed 0, drive seed 0. Replayed on the logs first (the GPS monitor's estimate through each
# drive's fixes and controls), the check flags no tick of the other 35 *_departure drives of
# other_tracks nor of the 291 GPS-fault drives on the default oval, so those drives are the same
# tick for tick with it; this drive is the same until 24.5 s, where it flags.
#   ebnn-drake campaign --spec docs/results/departure_grip/spec.yaml --out runs/campaigns/departure_grip
name: departure_grip
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
drives:
  - name: narrow_departure
    config: {track: {width_m: 2.4}}
    scenarios: ["stretch:gps=jump@1"]
    seeds: [0]
    laps: 3
