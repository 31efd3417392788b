track: {straight_length_m: 10.0, radius_m: 8.0, width_m: 2.3}
