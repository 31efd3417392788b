track: {straight_length_m: 10.0, radius_m: 4.5}
