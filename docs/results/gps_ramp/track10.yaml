track: {straight_length_m: 17.0, radius_m: 5.8, width_m: 2.9}
