name: tuned_baselines
description: >
  The generalisation's twenty models at the nearly clean level (0.1%) and fandisk's three relative levels
  (0.5%, 1%, 2% of the largest bounding-box side), one noise seed: pcsd's default config, untuned, against
  every baseline tuned per cell (the grid point with the lowest MSE on that very cell, an oracle no user
  has). The grids are Table 1's, widened where its choices on these models fell at an edge. The issue's
  bar: never worse than the input, and below the best tuned baseline.
models:
  - {mesh: ../../data/meshes/elk.off}
  - {mesh: ../../data/meshes/head.off}
  - {mesh: ../../data/meshes/mushroom.off}
  - {mesh: ../../data/meshes/triceratops.off}
  - {mesh: ../../data/meshes/dino.off}
  - {mesh: ../../data/meshes/homer.off}
  - {mesh: ../../data/meshes/lion.off}
  - {mesh: ../../data/meshes/knot1.off}
  - {mesh: ../../data/meshes/femur.off}
  - {mesh: ../../data/meshes/boeing.off}
  - {mesh: ../../data/meshes/bones.off}
  - {mesh: ../../data/meshes/handle.off}
  - {mesh: ../../data/meshes/bear.off}
  - {mesh: ../../data/meshes/man.off}
  - {mesh: ../../data/meshes/mannequin-devil.off}
  - {mesh: ../../data/meshes/ChineseDragon-10kv.off}
  - {mesh: ../../data/meshes/cheese.off}
  - {mesh: ../../data/meshes/turbine.off}
  - {mesh: ../../data/meshes/rotor_small.off}
  - {mesh: ../../data/meshes/anchor_dense.off}
noise: {kinds: [gaussian], levels: [0.001, 0.005, 0.01, 0.02], units: relative}
seeds: [1]
methods:
  - {name: pcsd, config: ../default.yaml}
  - name: mls
    config: ../mls.yaml
    grid: {mls.radius: [2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.5, 7.0, 9.0]}
  - name: bilateral
    set: {method: bilateral}
    grid: {bilateral.sigma_c: [0.5, 1.0, 1.5, 2.0, 3.0, 4.0], bilateral.sigma_s: [0.25, 0.5, 1.0, 2.0], bilateral.iterations: [1, 2]}
  - name: nlm
    set: {method: nlm}
    grid: {nlm.radius: [2.0, 3.0, 4.0], nlm.h: [0.25, 0.5, 1.0, 2.0, 4.0]}
  - name: pcl_mls
    set: {method: pcl_mls}
    grid: {pcl_mls.radius: [2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 8.0, 10.0, 12.0]}   # × the point spacing
  - name: cgal_jet
    set: {method: cgal_jet}
    grid: {cgal_jet.k: [8, 12, 18, 24, 36, 48, 64, 96], cgal_jet.iterations: [1, 2, 3, 4, 5, 6]}
  - name: cgal_bilateral
    set: {method: cgal_bilateral}
    grid: {cgal_bilateral.k: [15, 30, 60], cgal_bilateral.sharpness_angle: [10, 15, 30, 45], cgal_bilateral.iterations: [1, 3], cgal_bilateral.normal_k: [18, 30]}
render: false
