format: 1
command: "x"
fitted_on: []
fused_bias: 0.1
agents:
  a:
    version: "1"
    any:
      method: isotonic
      samples: 3
      confidence: [0.9, 0.1]
      probability: [0.5]
  b:
    any: {method: platt, a: .inf, b: -1e400, samples: -2}
