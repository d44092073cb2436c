# The paper's method as published (Rosman, Dubrovina, Kimmel 2013, Algorithm 1 and Section 2).
# Where the paper gives no value, the choice is ours and marked "(unstated)".
method: pcsd
noise:
  sigma: auto
  check: none            # the paper takes σ as known; our estimate is used as it comes
  bound: none
pipeline:
  phases: 2              # phase I hard thresholding, phase II Wiener filtering
  thin: 0                # every point takes part, however dense the cloud
  outliers: 0            # every point stays where phase II puts it
pilot:
  type: mls              # step 1: initial estimate by MLS (PCL's in the paper; radius unstated)
  robust: 0              # plain least squares, as PCL's
  scales: 1              # one radius for every point, as PCL's
sampling:
  type: fps
  count: 400             # P = 400 collaborative groups
patch:
  radius: 2.5            # r0 (unstated), × the point spacing
  sparse: skip           # a fixed r0: smaller patches are not used
  min_points: 8
similarity:
  type: quadratic_distance   # eq. (1) with the quadratic distance approximant [PH03, MGPG04]
  init: mean             # "initialized by aligning the means of the two patches"
  window: 1000           # patches around the nearest 1000 vertices
  preselect: 0           # every candidate is aligned
  mu: 1.0                # μ of eq. (2) (unstated), × σ
  max_group: 1000        # every candidate under μ joins the group (no cap in the paper)
laplacian:
  type: knn_graph        # "nearest-neighbour graph-Laplacian"
  eigenvectors: 100      # "the first 100 eigenfunctions sufficed"
estimate:
  blend: none            # each group's shrunk estimate as it is
aggregation:
  type: paper            # eq. (6) × eq. (7) × inverse density
  quality: normal
phase1:
  shrinkage: {type: hard_threshold, lambda: 2.7}   # eqs. (3)-(5); λ (unstated) as in BM3D
phase2:
  shrinkage: {type: wiener, noise: paper}          # eq. (10)
