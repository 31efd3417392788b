# Does ONNX Runtime in the loop leave the closed-loop results where torch put them (issue
# #10)? The shipped learners (training seed 0), 10 drive seeds, in both runtimes: the paper
# schedule (crash counts and usage per lap block) and each learner alone with its sensor
# corrupted after 4 laps (crash counts and the lap of the crash) should agree within the
# intervals. Drive keys differ by grid, so the runtimes never share a result.
#   ebnn-drake campaign --spec onnx_check --out runs/campaigns/onnx_check
name: onnx_check
learner_sets:
  - {name: s0, group: shipped, models: shipped/cpu_expert100}
drives:
  - {name: paper_torch, scenarios: [paper], selectors: [{density_gate: false, monitors: {enabled: false}}], seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9],
     config: {inference: torch}}
  - {name: paper_onnx, scenarios: [paper], selectors: [{density_gate: false, monitors: {enabled: false}}], seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9],
     config: {inference: onnx}}
  - {name: alone_torch, controllers: [gps, left, right], scenarios: ["{controller}_after_4"],
     laps: 6, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], config: {inference: torch}}
  - {name: alone_onnx, controllers: [gps, left, right], scenarios: ["{controller}_after_4"],
     laps: 6, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], config: {inference: onnx}}
