camera:
  height_m: 0.3
  hfov_deg: 90
  pitch_deg: -5
  roll_deg: 1
danger:
  distance_m: 0.5
  ttc_s: 2
