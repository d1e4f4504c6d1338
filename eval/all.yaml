# Every labelled clip at once, generated and real, so one report gives the
# system-against-single-agent comparison over all of them. Make the generated
# suite first (build/bin/scenegen --out build/scenarios), then, from the
# repository root:
#   build/bin/monocle eval --manifest eval/all.yaml --out build/eval-all
# Paths are relative to this file; a real clip whose source is absent is skipped.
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
  # Approach to a castle model; obstacle column empty (no danger threshold):
  # detection is not scored, TTC is (nominal 10 fps).
  - name: castle_simu
    source: ../../shared/data/castle_simu/frames
    fps: 10
    labels: ../../shared/data/castle_simu/labels.csv
  # Camera about 45 degrees down at a textured floor and a cube lying on it.
  - name: visp_cube_floor
    source: ../../shared/data/visp_cube_floor/frames
    fps: 25
    pitch: -45
    labels: ../../shared/data/visp_cube_floor/labels.csv
  # Plain wall with a looming cup: no labels, run for the pictures only.
  - name: cup_plain_wall
    source: ../../shared/data/cup_plain_wall/cup.mp4
