# Confidence calibration for monocle's arbiters: per agent, the measured
# probability that its obstacle answer is right given its confidence
# (docs/calibration.md). Written by the command below; do not edit by hand,
# run it again.
format: 1
command: "monocle calibrate-confidence --manifest eval/calibration.yaml --set train --out config/calibration.yaml"
fitted_on:
  - "plain_wall_approach-s1"
  - "colourful_obstacle_approach-s1"
  - "floor_object_from_above-s1"
  - "plain_floor_from_above-s1"
  - "free_corridor-s1"
  - "sideways_pan-s1"
  - "mixed_tour-s1"
  - "far_wall_stop-s1"
  - "far_wall_approach_near-s1"
  - "plain_corridor-s1"
  - "floor_object_level-s1"
  - "obstacle_approach_stop-s1"
  - "foliage_clear-s1"
  - "foliage_near-s1"
  - "low_contrast_approach-s1"
  - "plain_wall_approach-s2"
  - "colourful_obstacle_approach-s2"
  - "floor_object_from_above-s2"
  - "plain_floor_from_above-s2"
  - "free_corridor-s2"
  - "sideways_pan-s2"
  - "mixed_tour-s2"
  - "far_wall_stop-s2"
  - "far_wall_approach_near-s2"
  - "plain_corridor-s2"
  - "floor_object_level-s2"
  - "obstacle_approach_stop-s2"
  - "foliage_clear-s2"
  - "foliage_near-s2"
  - "low_contrast_approach-s2"
  - "drone_corridor_01"
  - "drone_corridor_07"
  - "drone_corridor_12"
  - "drone_corridor_18"
fused_bias: 0.7229941328631309
agents:
  optical_flow:
    version: "2.0.0"
    fused_weight: 0.7991618396280649
    distance_error: 0.41638066389201017
    ttc_error: 0.25008987675350963
    any: {method: platt, a: 0.4680631650733025, b: 2.306627519644963, samples: 1476}
  appearance_variation:
    version: "2.0.0"
    fused_weight: 0.9373728233540237
    distance_error: 0.010194911710035417
    ttc_error: 0.02507960211748357
    any:
      method: isotonic
      samples: 1301
      confidence: [0.13560403263842574, 0.20000000298023224, 0.3535403697912035, 0.6433756505289385, 0.6681046655465817, 0.8997517666933726, 0.8999999761581421]
      probability: [0.7727272727272727, 0.8238636363636364, 0.8589743589743589, 0.9090909090909091, 0.9829059829059829, 0.9939024390243902, 0.9939024390243902]
  floor_detection:
    version: "3.1.0"
    fused_weight: 0.6743154945113378
    distance_error: 0.38668180000496344
    ttc_error: 0.4038274952802072
    any:
      method: isotonic
      samples: 1161
      confidence: [0.08413575683967976, 0.1247915051644668, 0.23974165320396423, 0.5114979927652868, 0.9114618216477653]
      probability: [0.49382716049382713, 0.7121212121212122, 0.8, 0.8760683760683761, 0.9255172413793104]
