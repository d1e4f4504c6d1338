include:
  - manifest: shared.yaml
    set: train
  - {manifest: /nonexistent/other.yaml}
