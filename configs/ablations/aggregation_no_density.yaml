# Ablation: aggregation without the inverse-density weight.
extends: ../default.yaml
aggregation:
  density: false
