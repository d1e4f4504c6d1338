# The drone_corridor episodes parameters may be tuned on (every other one, from 01).
# Real drone approaches down corridors (../shared/data/drone_corridor, README there):
# 856x480 JPEG frames 0.2 s apart, sensor distance per frame, obstacle = nearer than 1.5 m.
# One camera setting for every episode: cameras/drone_corridor.yaml. From the repository root:
#   build/bin/monocle eval --manifest eval/drone-corridor-tune.yaml --out build/eval-drone-corridor-tune
# Paths are relative to this file; an episode whose folder is absent is skipped.
clips:
  - name: drone_corridor_01
    source: ../../shared/data/drone_corridor/episode_01/frames
    fps: 5
    labels: ../../shared/data/drone_corridor/episode_01/labels.csv
    camera: cameras/drone_corridor.yaml
  - name: drone_corridor_07
    source: ../../shared/data/drone_corridor/episode_07/frames
    fps: 5
    labels: ../../shared/data/drone_corridor/episode_07/labels.csv
    camera: cameras/drone_corridor.yaml
  - name: drone_corridor_12
    source: ../../shared/data/drone_corridor/episode_12/frames
    fps: 5
    labels: ../../shared/data/drone_corridor/episode_12/labels.csv
    camera: cameras/drone_corridor.yaml
  - name: drone_corridor_18
    source: ../../shared/data/drone_corridor/episode_18/frames
    fps: 5
    labels: ../../shared/data/drone_corridor/episode_18/labels.csv
    camera: cameras/drone_corridor.yaml
