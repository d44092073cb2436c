# Ablation: aggregation without the shrinkage-quality weight of eq. (7).
extends: ../default.yaml
aggregation:
  quality: none
