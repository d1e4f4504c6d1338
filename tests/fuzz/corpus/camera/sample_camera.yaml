# camera of the bundled sample, as rendered (tools/scenegen at commit 7e9ef36,
# scenario mixed_tour): 1.0 m high, 60 degree horizontal field of view; the
# per-frame pitch is in imu.csv.
camera:
  height_m: 1.0
  hfov_deg: 60.0
# the danger rule the sample's labels use: nearer than 1.5 m, no TTC rule
danger:
  distance_m: 1.5
