# Ablation: BM3D's aggregation weight instead of eq. (7): σ² over the noise variance of the group's
# normal-coordinate estimate (Σ_k ‖φ_k‖² g_k² σ_k² / n), so groups that keep fewer coefficients, or
# average more points, count more.
extends: ../default.yaml
aggregation:
  quality: variance
