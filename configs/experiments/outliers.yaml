name: outliers
description: >
  Gaussian noise plus 1% of the points replaced by uniform outliers in the (grown) bounding box.
models:
  - {name: fandisk, mesh: ../../data/meshes/fandisk.off}
  - {mesh: ../../data/meshes/mech-holes-shark.off}
noise: {kinds: [outliers], levels: [0.005, 0.01], units: relative, outlier_fraction: 0.01}
seeds: [1]
methods:
  - {name: pcsd, config: ../default.yaml}
  - {name: pcsd_strays, config: ../default.yaml, set: {pipeline.outliers: 6}}
  - {name: mls, config: ../mls.yaml}
  - {name: cgal_jet, set: {method: cgal_jet}}
  - {name: cgal_bilateral, set: {method: cgal_bilateral}}
