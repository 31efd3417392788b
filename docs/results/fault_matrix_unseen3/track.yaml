track: {straight_length_m: 22.0, radius_m: 4.5, width_m: 3.2}
