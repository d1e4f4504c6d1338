# The synthetic suite with exact ground truth: every scenario for seeds 1-4.
# Make it first, from the repository root:   build/bin/scenegen --out build/scenarios
# then:   build/bin/monocle eval --manifest eval/generated.yaml --out build/eval-generated
# Paths are relative to this file; each clip's camera and danger rule are in its camera.yaml.
# Definitions: docs/evaluation.md. Regenerate this list with
#   build/bin/scenegen --print-manifest all --prefix ../build/scenarios/
clips:
  # level camera 1.28 m high walks at 1.08 m/s towards a plain painted wall (5.4 m to 0.43 m)
  - name: plain_wall_approach-s1
    source: ../build/scenarios/plain_wall_approach-s1/video.avi
    labels: ../build/scenarios/plain_wall_approach-s1/labels.csv
    imu: ../build/scenarios/plain_wall_approach-s1/imu.csv
    camera: ../build/scenarios/plain_wall_approach-s1/camera.yaml
  # level camera 0.97 m high walks at 1.39 m/s towards a colourful 0.9 m wide box in a brick room, stopping 0.51 m before it; light on at 2.2 s; motion blur (46 ms shutter)
  - name: colourful_obstacle_approach-s1
    source: ../build/scenarios/colourful_obstacle_approach-s1/video.avi
    labels: ../build/scenarios/colourful_obstacle_approach-s1/labels.csv
    imu: ../build/scenarios/colourful_obstacle_approach-s1/imu.csv
    camera: ../build/scenarios/colourful_obstacle_approach-s1/camera.yaml
  # camera 0.89 m high pitched -61.8 deg moves at 0.46 m/s over a textured floor and a 0.24 m high box on it
