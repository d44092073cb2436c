# Ablation: aggregation without a quality weight (neither eq. (7) nor the variance weight).
extends: ../default.yaml
aggregation:
  quality: none
