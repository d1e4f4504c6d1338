# The synthetic suite with exact ground truth. Make it first, from the
# repository root:   build/bin/scenegen --out build/scenarios
# then:              build/bin/monocle eval --manifest eval/generated.yaml --out build/eval-generated
# Paths are relative to this file. Definitions: docs/evaluation.md.
clips:
  - name: plain_wall_approach
    source: ../build/scenarios/plain_wall_approach/video.avi
    labels: ../build/scenarios/plain_wall_approach/labels.csv
    imu: ../build/scenarios/plain_wall_approach/imu.csv
  - name: colourful_obstacle_approach
    source: ../build/scenarios/colourful_obstacle_approach/video.avi
    labels: ../build/scenarios/colourful_obstacle_approach/labels.csv
    imu: ../build/scenarios/colourful_obstacle_approach/imu.csv
  - name: floor_object_from_above
    source: ../build/scenarios/floor_object_from_above/video.avi
    labels: ../build/scenarios/floor_object_from_above/labels.csv
    imu: ../build/scenarios/floor_object_from_above/imu.csv
  - name: plain_floor_from_above
    source: ../build/scenarios/plain_floor_from_above/video.avi
    labels: ../build/scenarios/plain_floor_from_above/labels.csv
    imu: ../build/scenarios/plain_floor_from_above/imu.csv
  - name: free_corridor
    source: ../build/scenarios/free_corridor/video.avi
    labels: ../build/scenarios/free_corridor/labels.csv
    imu: ../build/scenarios/free_corridor/imu.csv
  - name: sideways_pan
    source: ../build/scenarios/sideways_pan/video.avi
    labels: ../build/scenarios/sideways_pan/labels.csv
    imu: ../build/scenarios/sideways_pan/imu.csv
  - name: mixed_tour
    source: ../build/scenarios/mixed_tour/video.avi
    labels: ../build/scenarios/mixed_tour/labels.csv
    imu: ../build/scenarios/mixed_tour/imu.csv
