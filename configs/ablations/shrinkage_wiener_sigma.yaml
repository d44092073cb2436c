# Ablation: phase II Wiener filter with BM3D's noise power σ² instead of eq. (10)'s (c_orig − c_den)².
extends: ../default.yaml
phase2:
  shrinkage: {type: wiener, noise: sigma}
