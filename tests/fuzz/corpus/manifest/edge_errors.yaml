clips:
  - name: a
    source: a.avi
    fps: 15
    pitch: -30
    set: report
  - name: a
    source: b
    imu: i.csv
    pitch: 1
  - {name: "../x", source: ""}
  - [1, 2]
