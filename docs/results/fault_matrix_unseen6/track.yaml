track: {straight_length_m: 20.0, radius_m: 6.5, width_m: 2.5}
