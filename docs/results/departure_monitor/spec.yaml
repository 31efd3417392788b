# The TrackDepartureMonitor (monitors.departure_fraction 0.4, horizon 0.5 s; fixed before
# these ran from the logs of 720 drives on the default oval, docs/design.md §6) on the one
# fault-matrix condition where a drive left the track: GPS freeze with both cameras blacked
# out at p = 0.7, drive seeds 1-3 (seeds 1-2 were driven without the monitor in
# fault_matrix_gps_repeat, seed 3 in restart_gps_gate's settings), and the paper schedule's
# worst case for a false departure: 17 laps, drive seed 0. The ovals the learners never saw
# are in docs/results/other_tracks (*_departure grids).
#   ebnn-drake campaign --spec docs/results/departure_monitor/spec.yaml --out runs/campaigns/departure_monitor
name: departure_monitor
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
  - name: all_three
    scenarios: ["stretch:gps=freeze,left=blackout,right=blackout@0.7"]
    selectors: [{monitors: {departure_fraction: 0.4}}]
    seeds: [1, 2, 3]
    replay: false
  - name: paper
    scenarios: [paper]
    selectors: [{monitors: {departure_fraction: 0.4}}]
    seeds: [0]
