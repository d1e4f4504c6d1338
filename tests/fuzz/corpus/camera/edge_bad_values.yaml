danger: {distance_m: -1, ttc_s: .nan}
camera: [1, 2]
extra: 3
