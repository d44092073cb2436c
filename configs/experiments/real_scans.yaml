name: real_scans
description: >
  Real scans among CGAL's sample point sets, without ground truth: each method's output rendered side
  by side (as the paper's Fig. 9 does for a structured-light scan).
models:
  - {cloud: ../../data/points_3/oni.ply}
  - {cloud: ../../data/points_3/hippo1.ply}
  - {cloud: ../../data/points_3/kitten.xyz}
seeds: [1]
methods:
  - {name: pcsd, config: ../default.yaml}
  - {name: mls, config: ../mls.yaml}
  - {name: cgal_jet, set: {method: cgal_jet}}
  - {name: cgal_bilateral, set: {method: cgal_bilateral}}
