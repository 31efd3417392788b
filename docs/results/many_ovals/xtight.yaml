track: {straight_length_m: 6.0, radius_m: 3.8}
