# Ablation: each group's estimate as the shrinkage leaves it (the paper), without the SURE blend back
# towards the noisy coordinates.
extends: ../default.yaml
estimate:
  blend: none
