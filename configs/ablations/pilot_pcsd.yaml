# Ablation: Algorithm 1 iterated once more. The pilot is itself a cheap collaborative pass (phase I only,
# every point in one patch instead of three, over the default's robust MLS), so phase I matches patches
# and builds its bases on a collaboratively denoised guide. About 1.2x the default's time.
# Not the default: one seed across the noise sweep's eight models it was lower in 32 of 48 cells but up to
# +14% in others (docs/results.md, "A collaboratively denoised guide").
extends: ../default.yaml
pilot:
  type: pcsd
  pipeline: {phases: 1}
  sampling: {coverage: 1}
