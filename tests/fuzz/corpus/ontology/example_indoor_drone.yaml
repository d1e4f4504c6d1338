# An indoor drone flying corridors at about 1 m, camera level (the setting
# the drone_corridor evaluation uses: docs/results.md). Check it with
#   build/bin/monocle check --config config/examples/indoor_drone.yaml
version: 1

camera:
  height_m: 1.0
  hfov_deg: 85.0      # a ZED stereo camera's left image at HD720
  pitch_deg: 0

# It needs room to brake and turn: 1.5 m, or 2 s.
danger: {distance_m: 1.5, ttc_s: 2.0}

agents:
  optical_flow: {}
  appearance_variation: {}
  floor_detection: {}
