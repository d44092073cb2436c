name: ablations
description: >
  Every single-stage swap of configs/ablations/ against configs/default.yaml on fandisk at σ = 0.01,
  plus group sizes 1/4/16/32 and a sweep of μ (three noise seeds).
models:
  - {name: fandisk, mesh: ../../data/meshes/fandisk.off}
noise: {kinds: [gaussian], levels: [0.01], units: absolute}
seeds: [1, 2, 3]
ablations:
  base: ../default.yaml
  swaps:
    - {name: similarity_ceres, config: ../ablations/similarity_ceres.yaml}
    - {name: laplacian_belkin, config: ../ablations/laplacian_belkin.yaml}
    - {name: shrinkage_phase2_hard, config: ../ablations/shrinkage_phase2_hard.yaml}
    - {name: shrinkage_wiener_paper, config: ../ablations/shrinkage_wiener_paper.yaml}
    - {name: pilot_plain_mls, config: ../ablations/pilot_plain_mls.yaml}
    - {name: sampling_ess, config: ../ablations/sampling_ess.yaml}
    - {name: support_forward_search, config: ../ablations/support_forward_search.yaml}
    - {name: boundary_spectral, config: ../ablations/boundary_spectral.yaml}
    - {name: aggregation_no_spatial, config: ../ablations/aggregation_no_spatial.yaml}
    - {name: aggregation_no_quality, config: ../ablations/aggregation_no_quality.yaml}
    - {name: aggregation_no_density, config: ../ablations/aggregation_no_density.yaml}
    - {name: aggregation_quality_paper, config: ../ablations/aggregation_quality_paper.yaml}
    - {name: estimate_no_blend, config: ../ablations/estimate_no_blend.yaml}
    - {name: phases_1, set: {pipeline.phases: 1}}
    - {name: group_1, set: {similarity.max_group: 1}}
    - {name: group_4, set: {similarity.max_group: 4}}
    - {name: group_32, set: {similarity.max_group: 32, similarity.preselect: 64}}
    - {name: mu_0.25, set: {similarity.mu: 0.25}}
    - {name: mu_0.5, set: {similarity.mu: 0.5}}
    - {name: mu_2, set: {similarity.mu: 2.0}}
    - {name: mu_4, set: {similarity.mu: 4.0}}
    - {name: no_preselect, set: {similarity.preselect: 0}}
render: false
