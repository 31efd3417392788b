# The paper's schedule (faults.BUILTIN_SCENARIOS["paper"]) with one lap per block, for the
# tiny study of test_reproduce: Table I's four blocks in 5 laps instead of 17.
name: paper_short
laps: 5
windows:
  - {sensor: gps, fault: jump, start: 1, end: 2, unit: laps, probability: 0.7}
  - {sensor: left, fault: bars, start: 2, end: 4, unit: laps, probability: 0.7}
  - {sensor: right, fault: bars, start: 3, end: 4, unit: laps, probability: 0.7}
