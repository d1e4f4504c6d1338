# The real clips beside the project (../shared/data, see its README.md).
# Run from the repository root:
#   build/bin/monocle eval --manifest eval/shared.yaml --out build/eval-shared
# Paths are relative to this file; a clip whose source is absent is skipped.
clips:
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
