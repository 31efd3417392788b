# The mild end of every fault's severity range (the fault_matrix spec's `mild` grid), as a run
# config for `ebnn-drake sensitivity --config`.
gps: {jump_min_offset_m: 0.25, jump_max_offset_m: 1.0, drift_rate_mps: 0.05,
      noise_position_std_m: 0.2, noise_yaw_std_rad: 0.05}
cameras: {bar_thickness_px: 1, blur_kernel_px: 3, overexposure_gain: 1.5, noise_std: 10.0}
