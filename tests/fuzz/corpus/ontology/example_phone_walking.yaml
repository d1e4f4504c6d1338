# A phone held by a walking person: camera about 1.4 m high, tilted down
# towards the path; the phone's IMU gives the pitch per frame (--imu), this
# is the usual hold when it does not. Check it with
#   build/bin/monocle check --config config/examples/phone_walking.yaml
version: 1

camera:
  height_m: 1.4
  hfov_deg: 66.0      # a typical main phone camera, landscape
  pitch_deg: -20

# A walker needs a couple of steps: 1.2 m, or 2.5 s.
danger: {distance_m: 1.2, ttc_s: 2.5}

agents:
  optical_flow: {}
  appearance_variation: {}
  floor_detection: {}
