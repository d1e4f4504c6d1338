# The confidence calibration's split: fit on 'train', report on 'report', so no
# clip is scored by a calibration fitted on it (docs/calibration.md). The train
# set is the tune side of every suite, the report set the side no parameter was
# tuned on. Make the generated suite first (build/bin/scenegen --out
# build/scenarios); then, from the repository root, the shipped calibration is
#   build/bin/monocle calibrate-confidence --manifest eval/calibration.yaml --set train --out config/calibration.yaml
# and its figures
#   build/bin/monocle eval --manifest eval/calibration.yaml --set report --out build/eval-calibration --modes arbiter:most_confident,arbiter:calibrated,arbiter:fused
# Paths are relative to this file; a clip whose source is absent is skipped.
include:
  - {manifest: generated-tune.yaml, set: train}
  - {manifest: drone-corridor-tune.yaml, set: train}
  - {manifest: generated-report.yaml, set: report}
  - {manifest: drone-corridor-report.yaml, set: report}
  # One real clip of a camera looking down at a floor: report only (a
  # calibration is never fitted on a single clip's look).
  - {manifest: shared.yaml, set: report}
