version: 1
agents:
  optical_flow: {weight: 1
  floor_detection: {}
