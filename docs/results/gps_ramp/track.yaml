track: {straight_length_m: 15.0, radius_m: 6.8, width_m: 2.6}
