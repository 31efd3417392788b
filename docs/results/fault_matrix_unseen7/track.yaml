track: {straight_length_m: 13.0, radius_m: 7.0, width_m: 2.9}
