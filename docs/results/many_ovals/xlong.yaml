track: {straight_length_m: 30.0, radius_m: 10.0, width_m: 4.0}
