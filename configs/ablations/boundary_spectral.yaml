# Ablation: no boundary special case (the spectral estimator everywhere) instead of plane fits there.
extends: ../default.yaml
boundary:
  estimator: spectral
