track: {straight_length_m: 9.0, radius_m: 7.2, width_m: 3.4}
