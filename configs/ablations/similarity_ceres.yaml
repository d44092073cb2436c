# Ablation: Ceres point-to-plane ICP (robust Huber loss, 2σ) instead of the quadratic-distance ICP.
extends: ../default.yaml
similarity:
  type: ceres_point_to_plane
  loss: huber
  loss_scale: 2.0
  init: pca
  window: 200
  preselect: 32
  mu: 1.0
  max_group: 16
