# An ontology that runs {{name}} beside the three shipped agents. monocle run
# and monocle check use ./monocle.yaml when no --config is given, so from this
# folder `monocle run --source ...` runs it (README.md). Every key is in the
# installed docs, ontology.md.
version: 1
host:
  # The shipped config/calibration.yaml knows only the shipped agents; until
  # {{name}} is calibrated on your labelled clips (calibration.md), the
  # paper's arbiter, which compares the confidences as stated.
  arbiter: most_confident
agents:
  optical_flow: {}
  appearance_variation: {}
  floor_detection: {}
  {{name}}:
    params:
      unlike_sigmas: 4.0   # every parameter: monocle plugins {{name}}
