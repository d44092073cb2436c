# Ablation: the Belkin–Sun–Wang point-cloud Laplacian (mass inner product) instead of the kNN graph.
extends: ../default.yaml
laplacian:
  type: belkin
  eigenvectors: 30
  inner_product: mass
