track: {straight_length_m: 12.0, radius_m: 5.5, width_m: 2.8}
