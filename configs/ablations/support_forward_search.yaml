# Ablation: forward-search support (Fleishman et al. 2005) instead of the whole collaborative patch.
extends: ../default.yaml
support:
  type: forward_search
