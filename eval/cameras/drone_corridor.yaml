# Camera of the ../shared/data/drone_corridor episodes, fixed before looking at
# any result from these clips (docs/results.md says why):
# - the source repository's capture code records the left image of a ZED stereo
#   camera at HD720 (1280x720); a ZED at HD720 has fx of about 700 px, so a
#   horizontal field of view of 2*atan(640/700) = 85 degrees. The frames here
#   are that image scaled to 856x480 (same field of view, square pixels).
# - an indoor drone flying down a corridor, hovering at about 1 m: no height is
#   recorded; 1.0 m is the assumption (floor in the lower half of every frame).
# - roughly level in every frame (the data README); no attitude recorded.
camera:
  height_m: 1.0
  hfov_deg: 85.0
  pitch_deg: 0.0
  roll_deg: 0.0
# the rule the labels use: obstacle when the sensor reading is below 1.5 m; the
# labels have no TTC rule, so ttc_s is left out.
danger:
  distance_m: 1.5
