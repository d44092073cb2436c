# Ablation: phase II Wiener filter with eq. (10)'s noise power (c_orig − c_den)² (the paper) instead of the
# default's σ² (BM3D).
extends: ../default.yaml
phase2:
  shrinkage: {type: wiener, noise: paper}
