# The tune side of the synthetic suite: every scenario for seeds 1-2 (tune detection here).
# Make it first, from the repository root:   build/bin/scenegen --out build/scenarios
# then:   build/bin/monocle eval --manifest eval/generated-tune.yaml --out build/eval-generated-tune
# Paths are relative to this file; each clip's camera and danger rule are in its camera.yaml.
# Definitions: docs/evaluation.md. Regenerate this list with
#   build/bin/scenegen --print-manifest tune --prefix ../build/scenarios/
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
  - name: floor_object_from_above-s1
    source: ../build/scenarios/floor_object_from_above-s1/video.avi
    labels: ../build/scenarios/floor_object_from_above-s1/labels.csv
    imu: ../build/scenarios/floor_object_from_above-s1/imu.csv
    camera: ../build/scenarios/floor_object_from_above-s1/camera.yaml
  # camera 0.67 m high pitched -68.5 deg moves at 0.52 m/s over an empty low-contrast floor
  - name: plain_floor_from_above-s1
    source: ../build/scenarios/plain_floor_from_above-s1/video.avi
    labels: ../build/scenarios/plain_floor_from_above-s1/labels.csv
    imu: ../build/scenarios/plain_floor_from_above-s1/imu.csv
    camera: ../build/scenarios/plain_floor_from_above-s1/camera.yaml
  # level camera 0.94 m high walks at 0.47 m/s down a free 2.6 m wide corridor with brick walls; light off at 2.8 s; motion blur (39 ms shutter)
  - name: free_corridor-s1
    source: ../build/scenarios/free_corridor-s1/video.avi
    labels: ../build/scenarios/free_corridor-s1/labels.csv
    imu: ../build/scenarios/free_corridor-s1/imu.csv
    camera: ../build/scenarios/free_corridor-s1/camera.yaml
  # level camera 0.55 m high slides sideways at 0.97 m/s past a colourful wall 2.3 m away; light on at 2.0 s; motion blur (31 ms shutter)
  - name: sideways_pan-s1
    source: ../build/scenarios/sideways_pan-s1/video.avi
    labels: ../build/scenarios/sideways_pan-s1/labels.csv
    imu: ../build/scenarios/sideways_pan-s1/imu.csv
    camera: ../build/scenarios/sideways_pan-s1/camera.yaml
  # tour at 1.11 m/s, camera 0.81 m high: colourful box, turn to a plain wall, look down at an object on the floor; light off at 2.5 s; motion blur (59 ms shutter)
  - name: mixed_tour-s1
    source: ../build/scenarios/mixed_tour-s1/video.avi
    labels: ../build/scenarios/mixed_tour-s1/labels.csv
    imu: ../build/scenarios/mixed_tour-s1/imu.csv
    camera: ../build/scenarios/mixed_tour-s1/camera.yaml
  # level camera 0.71 m high walks at 1.33 m/s towards a plain wall 9.9 m away and stops 3.8 m before it; light off at 4.2 s
  - name: far_wall_stop-s1
    source: ../build/scenarios/far_wall_stop-s1/video.avi
    labels: ../build/scenarios/far_wall_stop-s1/labels.csv
    imu: ../build/scenarios/far_wall_stop-s1/imu.csv
    camera: ../build/scenarios/far_wall_stop-s1/camera.yaml
  # level camera 1.06 m high walks at 1.12 m/s from 6.5 m to 0.42 m before a plain wall and stays there; light on at 4.5 s; motion blur (54 ms shutter)
  - name: far_wall_approach_near-s1
    source: ../build/scenarios/far_wall_approach_near-s1/video.avi
    labels: ../build/scenarios/far_wall_approach_near-s1/labels.csv
    imu: ../build/scenarios/far_wall_approach_near-s1/imu.csv
    camera: ../build/scenarios/far_wall_approach_near-s1/camera.yaml
  # level camera 1.00 m high walks at 0.93 m/s down a free 2.0 m wide corridor with plain walls; light on at 3.2 s
  - name: plain_corridor-s1
    source: ../build/scenarios/plain_corridor-s1/video.avi
    labels: ../build/scenarios/plain_corridor-s1/labels.csv
    imu: ../build/scenarios/plain_corridor-s1/imu.csv
    camera: ../build/scenarios/plain_corridor-s1/camera.yaml
  # level camera (pitch 0) 0.46 m high walks at 1.14 m/s up to a 0.52 m high object on the floor, stopping 0.43 m before it; light off at 4.1 s; motion blur (37 ms shutter)
  - name: floor_object_level-s1
    source: ../build/scenarios/floor_object_level-s1/video.avi
    labels: ../build/scenarios/floor_object_level-s1/labels.csv
    imu: ../build/scenarios/floor_object_level-s1/imu.csv
    camera: ../build/scenarios/floor_object_level-s1/camera.yaml
  # level camera 1.10 m high walks at 0.86 m/s towards a colourful box, brakes and rests 2.02 m before it: near but not closing; light off at 3.5 s; motion blur (55 ms shutter)
  - name: obstacle_approach_stop-s1
    source: ../build/scenarios/obstacle_approach_stop-s1/video.avi
    labels: ../build/scenarios/obstacle_approach_stop-s1/labels.csv
    imu: ../build/scenarios/obstacle_approach_stop-s1/imu.csv
    camera: ../build/scenarios/obstacle_approach_stop-s1/camera.yaml
  # level camera 1.44 m high walks at 0.64 m/s along a free 2.8 m wide path between hazy hedges; light off at 2.2 s
  - name: foliage_clear-s1
    source: ../build/scenarios/foliage_clear-s1/video.avi
    labels: ../build/scenarios/foliage_clear-s1/labels.csv
    imu: ../build/scenarios/foliage_clear-s1/imu.csv
    camera: ../build/scenarios/foliage_clear-s1/camera.yaml
  # level camera 0.33 m high walks at 0.37 m/s into a hazy, over-exposed hedge (2.3 m to 0.43 m); light off at 3.6 s
  - name: foliage_near-s1
    source: ../build/scenarios/foliage_near-s1/video.avi
    labels: ../build/scenarios/foliage_near-s1/labels.csv
    imu: ../build/scenarios/foliage_near-s1/imu.csv
    camera: ../build/scenarios/foliage_near-s1/camera.yaml
  # level camera 0.40 m high walks at 1.34 m/s up to a low-contrast plastered block in a room of the same tone (8.3 m to 0.63 m); light off at 4.0 s
  - name: low_contrast_approach-s1
    source: ../build/scenarios/low_contrast_approach-s1/video.avi
    labels: ../build/scenarios/low_contrast_approach-s1/labels.csv
    imu: ../build/scenarios/low_contrast_approach-s1/imu.csv
    camera: ../build/scenarios/low_contrast_approach-s1/camera.yaml
  # level camera 1.18 m high walks at 1.20 m/s towards a plain painted wall (7.1 m to 0.42 m); light off at 2.7 s; motion blur (49 ms shutter)
  - name: plain_wall_approach-s2
    source: ../build/scenarios/plain_wall_approach-s2/video.avi
    labels: ../build/scenarios/plain_wall_approach-s2/labels.csv
    imu: ../build/scenarios/plain_wall_approach-s2/imu.csv
    camera: ../build/scenarios/plain_wall_approach-s2/camera.yaml
  # level camera 0.71 m high walks at 0.98 m/s towards a colourful 1.0 m wide box in a brick room, stopping 0.60 m before it; light off at 2.8 s; motion blur (36 ms shutter)
  - name: colourful_obstacle_approach-s2
    source: ../build/scenarios/colourful_obstacle_approach-s2/video.avi
    labels: ../build/scenarios/colourful_obstacle_approach-s2/labels.csv
    imu: ../build/scenarios/colourful_obstacle_approach-s2/imu.csv
    camera: ../build/scenarios/colourful_obstacle_approach-s2/camera.yaml
  # camera 0.98 m high pitched -51.7 deg moves at 0.35 m/s over a textured floor and a 0.49 m high box on it; light on at 1.9 s; motion blur (42 ms shutter)
  - name: floor_object_from_above-s2
    source: ../build/scenarios/floor_object_from_above-s2/video.avi
    labels: ../build/scenarios/floor_object_from_above-s2/labels.csv
    imu: ../build/scenarios/floor_object_from_above-s2/imu.csv
    camera: ../build/scenarios/floor_object_from_above-s2/camera.yaml
  # camera 0.52 m high pitched -62.9 deg moves at 0.71 m/s over an empty low-contrast floor; motion blur (54 ms shutter)
  - name: plain_floor_from_above-s2
    source: ../build/scenarios/plain_floor_from_above-s2/video.avi
    labels: ../build/scenarios/plain_floor_from_above-s2/labels.csv
    imu: ../build/scenarios/plain_floor_from_above-s2/imu.csv
    camera: ../build/scenarios/plain_floor_from_above-s2/camera.yaml
  # level camera 1.30 m high walks at 0.86 m/s down a free 2.4 m wide corridor with brick walls; light off at 3.5 s
  - name: free_corridor-s2
    source: ../build/scenarios/free_corridor-s2/video.avi
    labels: ../build/scenarios/free_corridor-s2/labels.csv
    imu: ../build/scenarios/free_corridor-s2/imu.csv
    camera: ../build/scenarios/free_corridor-s2/camera.yaml
  # level camera 0.89 m high slides sideways at 0.46 m/s past a colourful wall 2.2 m away; motion blur (37 ms shutter)
  - name: sideways_pan-s2
    source: ../build/scenarios/sideways_pan-s2/video.avi
    labels: ../build/scenarios/sideways_pan-s2/labels.csv
    imu: ../build/scenarios/sideways_pan-s2/imu.csv
    camera: ../build/scenarios/sideways_pan-s2/camera.yaml
  # tour at 1.46 m/s, camera 1.02 m high: colourful box, turn to a plain wall, look down at an object on the floor; light on at 3.0 s; motion blur (56 ms shutter)
  - name: mixed_tour-s2
    source: ../build/scenarios/mixed_tour-s2/video.avi
    labels: ../build/scenarios/mixed_tour-s2/labels.csv
    imu: ../build/scenarios/mixed_tour-s2/imu.csv
    camera: ../build/scenarios/mixed_tour-s2/camera.yaml
  # level camera 0.92 m high walks at 1.35 m/s towards a plain wall 8.6 m away and stops 3.8 m before it; light on at 2.3 s; motion blur (48 ms shutter)
  - name: far_wall_stop-s2
    source: ../build/scenarios/far_wall_stop-s2/video.avi
    labels: ../build/scenarios/far_wall_stop-s2/labels.csv
    imu: ../build/scenarios/far_wall_stop-s2/imu.csv
    camera: ../build/scenarios/far_wall_stop-s2/camera.yaml
  # level camera 0.44 m high walks at 1.44 m/s from 7.7 m to 0.48 m before a plain wall and stays there; motion blur (44 ms shutter)
  - name: far_wall_approach_near-s2
    source: ../build/scenarios/far_wall_approach_near-s2/video.avi
    labels: ../build/scenarios/far_wall_approach_near-s2/labels.csv
    imu: ../build/scenarios/far_wall_approach_near-s2/imu.csv
    camera: ../build/scenarios/far_wall_approach_near-s2/camera.yaml
  # level camera 0.79 m high walks at 1.06 m/s down a free 2.2 m wide corridor with plain walls; light on at 3.4 s
  - name: plain_corridor-s2
    source: ../build/scenarios/plain_corridor-s2/video.avi
    labels: ../build/scenarios/plain_corridor-s2/labels.csv
    imu: ../build/scenarios/plain_corridor-s2/imu.csv
    camera: ../build/scenarios/plain_corridor-s2/camera.yaml
  # level camera (pitch 0) 0.32 m high walks at 0.94 m/s up to a 0.56 m high object on the floor, stopping 0.43 m before it; motion blur (51 ms shutter)
  - name: floor_object_level-s2
    source: ../build/scenarios/floor_object_level-s2/video.avi
    labels: ../build/scenarios/floor_object_level-s2/labels.csv
    imu: ../build/scenarios/floor_object_level-s2/imu.csv
    camera: ../build/scenarios/floor_object_level-s2/camera.yaml
  # level camera 1.17 m high walks at 0.98 m/s towards a colourful box, brakes and rests 2.33 m before it: near but not closing
  - name: obstacle_approach_stop-s2
    source: ../build/scenarios/obstacle_approach_stop-s2/video.avi
    labels: ../build/scenarios/obstacle_approach_stop-s2/labels.csv
    imu: ../build/scenarios/obstacle_approach_stop-s2/imu.csv
    camera: ../build/scenarios/obstacle_approach_stop-s2/camera.yaml
  # level camera 0.79 m high walks at 0.87 m/s along a free 2.8 m wide path between hazy hedges; motion blur (38 ms shutter)
  - name: foliage_clear-s2
    source: ../build/scenarios/foliage_clear-s2/video.avi
    labels: ../build/scenarios/foliage_clear-s2/labels.csv
    imu: ../build/scenarios/foliage_clear-s2/imu.csv
    camera: ../build/scenarios/foliage_clear-s2/camera.yaml
  # level camera 1.27 m high walks at 0.55 m/s into a hazy, over-exposed hedge (2.9 m to 0.53 m); light off at 1.7 s
  - name: foliage_near-s2
    source: ../build/scenarios/foliage_near-s2/video.avi
    labels: ../build/scenarios/foliage_near-s2/labels.csv
    imu: ../build/scenarios/foliage_near-s2/imu.csv
    camera: ../build/scenarios/foliage_near-s2/camera.yaml
  # level camera 0.81 m high walks at 1.00 m/s up to a low-contrast plastered block in a room of the same tone (5.8 m to 0.60 m)
  - name: low_contrast_approach-s2
    source: ../build/scenarios/low_contrast_approach-s2/video.avi
    labels: ../build/scenarios/low_contrast_approach-s2/labels.csv
    imu: ../build/scenarios/low_contrast_approach-s2/imu.csv
    camera: ../build/scenarios/low_contrast_approach-s2/camera.yaml
