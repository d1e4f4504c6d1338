clips: []
extra: 1
