name: generalisation
description: >
  The default config on twenty CGAL sample models that no other experiment uses, none of which any default was
  chosen on: CAD and organic, open and closed, coarse (1,165 vertices) to dense (17,495), a thin structure
  (knot1's tube) among them. Nearly clean (0.1%) to heavy (4%) noise, with fandisk's three levels (0.5%, 1%,
  2%) among them, relative to each model's largest bounding-box side (one noise seed).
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
noise: {kinds: [gaussian], levels: [0.001, 0.005, 0.01, 0.02, 0.04], units: relative}
seeds: [1]
methods:
  - {name: pcsd, config: ../default.yaml}
  - {name: mls, config: ../mls.yaml}
  - {name: bilateral, set: {method: bilateral}}
  - {name: cgal_jet, set: {method: cgal_jet}}
  - {name: cgal_bilateral, set: {method: cgal_bilateral}}
render: false
