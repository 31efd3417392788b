# Does ONNX Runtime in the loop leave the closed-loop results where torch put them (issue
# #10)? The paper campaign's conditions on the three shipped training seeds, 10 drive seeds
# each, in both runtimes: crash counts and usage per lap block should agree within the
# intervals. Drive keys differ by grid, so the runtimes never share a result.
#   ebnn-drake campaign --spec onnx_check --out runs/campaigns/onnx_check
name: onnx_check
learner_sets:
  - {name: s0, group: shipped, models: shipped}
  - {name: s1, group: shipped, models: shipped/cpu_s1}
  - {name: s2, group: shipped, models: shipped/cpu_s2}
drives:
  - {name: paper_torch, scenarios: [paper], seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9],
     config: {inference: torch}}
  - {name: paper_onnx, scenarios: [paper], seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9],
     config: {inference: onnx}}
  - {name: alone_torch, controllers: [gps, left, right], scenarios: ["{controller}_after_4"],
     laps: 6, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], config: {inference: torch}}
  - {name: alone_onnx, controllers: [gps, left, right], scenarios: ["{controller}_after_4"],
     laps: 6, seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], config: {inference: onnx}}
