# Every sensor with its paper fault (GPS jump, gray bars on both cameras) at p = 1 from
# t = 15.0 s for 10 s, then clean: the fail-safe stop where the car is then, and the restart.
name: stop_at_15_0s
laps: 3
windows:
  - {sensor: gps, fault: jump, start: 15.0, end: 25.0, unit: seconds, probability: 1.0}
  - {sensor: left, fault: bars, start: 15.0, end: 25.0, unit: seconds, probability: 1.0}
  - {sensor: right, fault: bars, start: 15.0, end: 25.0, unit: seconds, probability: 1.0}
