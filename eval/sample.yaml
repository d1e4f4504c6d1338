# The bundled sample (tests/data/sample: a generated tour, 150 frames, with
# labels, IMU and camera), for a first evaluation that needs nothing else:
#   monocle eval --manifest eval/sample.yaml --out out/eval
# It is also what the README's example runs (tests/docs_examples.py).
# Paths are relative to this file.
clips:
  - name: sample
    source: ../tests/data/sample/video.avi
    labels: ../tests/data/sample/labels.csv
    imu: ../tests/data/sample/imu.csv
    camera: ../tests/data/sample/camera.yaml
