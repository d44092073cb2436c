# Ablation: the paper's shrinkage-quality weight of eq. (7), ‖S(f)‖ / ‖f‖ of the normal coordinate,
# instead of BM3D's σ² over the noise variance of the group's estimate.
extends: ../default.yaml
aggregation:
  quality: normal
