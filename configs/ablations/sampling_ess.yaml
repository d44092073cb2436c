# Ablation: seeds by effective sample size (eq. 9) instead of FPS by coverage.
extends: ../default.yaml
sampling:
  type: ess
  target: 3.0
