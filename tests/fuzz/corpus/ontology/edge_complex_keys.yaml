agents:
  optical_flow:
    enabled: true
    params: {max_corners: -1, x: [1, {a: b}]}
  ? [a, b]
  : 1
host: {isolation: process, unknown: 1}
camera: {height_m: .nan, vfov_deg: 1e999}
