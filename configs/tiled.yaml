# configs/default.yaml made tile-invariant, for `pcsd denoise --tile-size` (clouds too large for one run):
# the output of a tiled run equals the untiled run of this config, point for point.
#  - seeds are drawn by FPS in each cell of a grid of 4 r0 on its own (sampling.block), not over the whole
#    cloud, so any tile holding a cell and its surroundings picks the same seeds;
#  - the pre-selection's descriptors are standardised over each group's window, not the whole cloud.
# Measured against default.yaml (fandisk, 3 noise seeds, untiled): see docs/performance.md, "Tiled runs".
extends: default.yaml
sampling:
  block: 4
similarity:
  descriptor_scale: window
