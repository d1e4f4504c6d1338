# A car's dash camera: 1.3 m above the road, level, wide. At road speeds the
# time to contact matters more than metres; give the speed with --odometry or
# --speed so that flow can say how far too. Check it with
#   build/bin/monocle check --config config/examples/car_dashcam.yaml
version: 1

camera:
  height_m: 1.3
  hfov_deg: 90.0
  pitch_deg: 0

# Two seconds is the usual following-distance rule; 8 m when crawling.
danger: {distance_m: 8.0, ttc_s: 2.0}

agents:
  optical_flow: {}
  appearance_variation: {}
  floor_detection: {}
