track: {width_m: 2.4}
