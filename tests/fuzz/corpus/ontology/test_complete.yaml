# Every key set, for the test that checks each lands in the right field.
version: 1
host:
  plugin_path: ../plugins-here
  schedule: all-threads
  arbiter: most_confident
  hysteresis: 0.2
  threads: 4
  quarantine_after: 7
  log_level: debug
agents:
  optical_flow:
    enabled: true
    weight: 1.5
    period: {min: 2, max: 8}
    params:
      max_corners: 200
      pyramid: true
      method: lucas_kanade
  appearance_variation:
    enabled: false
    weight: 0
    params:
      entropy_threshold: 5.25
      label: "7"
  floor_detection: {}
