track: {straight_length_m: 22.0, radius_m: 8.0}
