name: table1_fandisk
description: >
  The paper's Table 1: fandisk (CGAL's data/meshes/fandisk.off, the paper's model at its scale) with
  Gaussian noise of σ = 0.005, 0.01, 0.02, three noise seeds, every method tuned by grid search on the
  mean MSE over seeds, as the paper says it tuned its baselines; its published rows beside ours.
models:
  - {name: fandisk, mesh: ../../data/meshes/fandisk.off}
noise: {kinds: [gaussian], levels: [0.005, 0.01, 0.02], units: absolute}
seeds: [1, 2, 3]
methods:
  - name: pcsd
    config: ../default.yaml
    grid: {phase1.shrinkage.lambda: [3.5, 5.5], similarity.mu: [1.0, 2.0], similarity.max_group: [16, 32], patch.radius: [2.5, 3.0], pilot.scales: [1, 3]}
  - name: mls
    config: ../mls.yaml
    grid: {mls.radius: [3.0, 3.5, 4.0, 4.5, 5.5]}
  - name: bilateral
    set: {method: bilateral}
    grid: {bilateral.sigma_c: [1.5, 2.0, 3.0], bilateral.sigma_s: [1.0, 2.0], bilateral.iterations: [1, 2]}
  - name: nlm
    set: {method: nlm}
    grid: {nlm.radius: [2.0, 3.0], nlm.h: [0.5, 1.0, 2.0]}
  - name: pcl_mls
    set: {method: pcl_mls}
    grid: {pcl_mls.radius: [2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0]}   # × the point spacing
  - name: cgal_jet
    set: {method: cgal_jet}
    grid: {cgal_jet.k: [12, 18, 24, 36], cgal_jet.iterations: [1, 2, 3]}
  - name: cgal_bilateral
    set: {method: cgal_bilateral}
    grid: {cgal_bilateral.k: [30, 60], cgal_bilateral.sharpness_angle: [15, 30, 45], cgal_bilateral.iterations: [1, 3], cgal_bilateral.normal_k: [18, 30]}
published:
  - {name: "paper — noisy surface", values: {0.005: [2.58e-5, 1.24e-5], 0.01: [1.01e-4, 4.97e-5], 0.02: [3.86e-4, 1.82e-4]}}
  - {name: "paper — NL means", values: {0.005: [1.42e-5, 4.44e-6], 0.01: [3.87e-5, 1.24e-5], 0.02: [1.08e-4, 3.49e-4]}}
  - {name: "paper — bilateral", values: {0.005: [1.27e-5, 2.52e-6], 0.01: [2.60e-5, 0.84e-5], 0.02: [8.04e-5, 2.71e-5]}}
  - {name: "paper — MLS (PCL)", values: {0.005: [1.23e-5, 4.22e-6], 0.01: [2.88e-5, 1.01e-5], 0.02: [7.89e-5, 3.03e-5]}}
  - {name: "paper — proposed, phase I", values: {0.005: [1.06e-5, 2.60e-6], 0.01: [1.88e-5, 4.99e-6], 0.02: [6.36e-5, 1.65e-5]}}
  - {name: "paper — proposed, phase II", values: {0.005: [0.96e-5, 1.67e-6], 0.01: [1.54e-5, 4.83e-6], 0.02: [5.26e-5, 1.38e-5]}}
