# Five mistakes; the loader must report them all at once.
version: 1
host:
  threads: 0
  schedul: adaptive
agents:
  optical_flow:
    wieght: 2
    period: {min: 1, max: 10}
  appearance_variation:
    enabled: maybe
    enabled: true
