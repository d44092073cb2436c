# Ablation: aggregation without the spatial weight of eq. (6).
extends: ../default.yaml
aggregation:
  spatial: false
