cameras: {sensor_noise_std: 2.0}
