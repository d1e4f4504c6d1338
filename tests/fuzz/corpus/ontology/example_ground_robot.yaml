# A small ground robot: camera 0.30 m above the floor, looking slightly down,
# driving at walking pace or less. Check it with
#   build/bin/monocle check --config config/examples/ground_robot.yaml
version: 1

camera:
  height_m: 0.30
  hfov_deg: 62.2      # a Raspberry Pi camera module v2
  pitch_deg: -5       # mounted looking slightly down

# It can stop within half a metre; flag anything nearer than 0.5 m or less
# than 1.5 s away.
danger: {distance_m: 0.5, ttc_s: 1.5}

agents:
  optical_flow: {}
  appearance_variation: {}
  floor_detection: {}
