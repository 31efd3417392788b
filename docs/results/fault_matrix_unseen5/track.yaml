track: {straight_length_m: 16.0, radius_m: 5.0, width_m: 2.6}
