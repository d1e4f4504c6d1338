clips:
  - ? {name: a}
    : source
