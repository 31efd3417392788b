track: {straight_length_m: 11.0, radius_m: 6.0, width_m: 2.7}
