# The Belkin Laplacian section of configs/ablations/laplacian_belkin.yaml (without its extends:).
laplacian:
  type: belkin
  eigenvectors: 30
  inner_product: mass
