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
fused_bias: 0.9974107708682064
agents:
  optical_flow:
    version: "2.0.0"
    fused_weight: 0.8150275524370495
    distance_error: 0.4313544317397936
    ttc_error: 0.25291530975342774
    any:
      method: isotonic
      samples: 1636
      confidence: [0.16108998089163964, 0.34868024289608, 0.5106628131249855, 0.6166740922785517, 0.7207534942058248, 0.8699825617107185]
      probability: [0.831858407079646, 0.8790322580645161, 0.8983050847457628, 0.9310344827586207, 0.954954954954955, 0.9636118598382749]
  appearance_variation:
    version: "2.0.0"
    fused_weight: 0.8219721969867042
    distance_error: 0.010167463661391256
    ttc_error: 0.02540954387421097
    any: {method: platt, a: 0.6529154265800613, b: 2.7621397539180923, samples: 2896}
  floor_detection:
    version: "3.2.0"
    fused_weight: 0.5411322853093925
    distance_error: 0.30161570206965105
    ttc_error: 0.2573240249543952
    obstacle:
      method: isotonic
      samples: 197
      confidence: [0.08377737698681427, 0.46899031745340986]
      probability: [0.4264705882352941, 0.6917293233082706]
    clear:
      method: isotonic
      samples: 2618
      confidence: [0.12897381869535918, 0.20356110815948011, 0.3199870927679923, 0.3753064279236011, 0.5890716394082275, 0.8845178493575957, 0.949999988079071]
      probability: [0.543450064850843, 0.8659217877094972, 0.890625, 0.9130434782608695, 0.939443535188216, 0.9516908212560387, 0.990909090909091]
