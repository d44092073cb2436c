name: noise_sweep
description: >
  Default configs across CGAL sample models, CAD and organic, at noise from 0.1% (nearly clean) to 4% of each model's
  largest bounding-box side (one noise seed).
models:
  - {mesh: ../../data/meshes/fandisk.off}
  - {mesh: ../../data/meshes/mech-holes-shark.off}
  - {mesh: ../../data/meshes/blade.off}
  - {mesh: ../../data/meshes/elephant.off}
  - {mesh: ../../data/meshes/bull.off}
  - {mesh: ../../data/meshes/cow.off}
  - {mesh: ../../data/meshes/camel.off}
  - {mesh: ../../data/meshes/hand.off}
noise: {kinds: [gaussian], levels: [0.001, 0.0025, 0.005, 0.01, 0.02, 0.04], units: relative}
seeds: [1]
methods:
  - {name: pcsd, config: ../default.yaml}
  - {name: mls, config: ../mls.yaml}
  - {name: bilateral, set: {method: bilateral}}
  - {name: cgal_jet, set: {method: cgal_jet}}
  - {name: cgal_bilateral, set: {method: cgal_bilateral}}
render: false
