# Ablation: phase II hard-thresholds again (on the regrouped basis) instead of Wiener filtering.
extends: ../default.yaml
phase2:
  shrinkage: {type: hard_threshold, lambda: 2.7}
