# What a user should run: the collaborative method with settings chosen on several CGAL models and
# synthetic shapes. Differences from configs/paper.yaml, and why:
#  - seeds by coverage (every point in ≥ 3 patches) instead of a fixed P = 400, which leaves points of
#    unevenly sampled models without estimates;
#  - K = 30 eigenvectors instead of 100: the threshold does the work, and fewer high-frequency vectors
#    keep less noise (fandisk σ = 0.01: 1.83e-5 against 2.05e-5 with K = 100);
#  - groups capped at the 16 best members, candidates from the W = 200 nearest patches, of which only the 32
#    with the closest rotation-invariant shape descriptor are aligned by ICP (2.5-3x faster, and as accurate
#    or better on fandisk, bunny and mech-holes-shark);
#  - ICP also tries PCA-frame initial alignments (the paper aligns means only).
method: pcsd
noise:
  sigma: auto            # estimated from the data; give a number when it is known
pipeline:
  phases: 2
pilot:
  type: mls              # σ-aware radius (radius_units: auto)
sampling:
  type: fps
  coverage: 3
patch:
  radius: 2.5            # r0 of eq. (8), × the point spacing
similarity:
  type: quadratic_distance
  init: pca
  window: 200
  preselect: 32
  mu: 1.0                # × σ
  max_group: 16
laplacian:
  type: knn_graph
  eigenvectors: 30
aggregation:
  type: paper
phase1:
  shrinkage: {type: hard_threshold, lambda: 2.7}
phase2:
  shrinkage: {type: wiener, noise: paper}
