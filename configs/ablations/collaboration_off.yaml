# Ablation: groups of one patch (no collaboration): what the collaborative groups buy.
extends: ../default.yaml
similarity:
  max_group: 1
