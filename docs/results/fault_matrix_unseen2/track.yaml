track: {straight_length_m: 18.0, radius_m: 7.5, width_m: 2.4}
