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
    - {name: similarity_ceres, config: ../ablations/similarity_ceres.yaml,
       note: "whether Ceres point-to-plane ICP (Huber loss) matches patches better than the quadratic-distance ICP"}
    - {name: laplacian_belkin, config: ../ablations/laplacian_belkin.yaml,
       note: "whether the Belkin–Sun–Wang Laplacian (mass inner product) gives a better basis than the kNN graph"}
    - {name: shrinkage_phase2_hard, config: ../ablations/shrinkage_phase2_hard.yaml,
       note: "whether phase II needs the Wiener filter of eq. (10) or a second hard threshold does as well"}
    - {name: shrinkage_wiener_paper, config: ../ablations/shrinkage_wiener_paper.yaml,
       note: "eq. (10)'s noise power (c_orig − c_den)² against BM3D's σ²"}
    - {name: pilot_plain_mls, config: ../ablations/pilot_plain_mls.yaml,
       note: "what the Tukey-reweighted pilot buys over the paper's plain least-squares MLS"}
    - {name: pilot_pcsd, config: ../ablations/pilot_pcsd.yaml,
       note: "a guide denoised collaboratively (one cheap phase-I pass over the MLS) instead of the MLS alone"}
    - {name: pilot_one_radius, set: {pilot.scales: 1},
       note: "what the pilot's ladder of radii (LPA-ICI, the widest its fits agree on) buys over one σ-aware radius"}
    - {name: sampling_ess, config: ../ablations/sampling_ess.yaml,
       note: "seeds by effective sample size (eq. 9) against FPS by coverage"}
    - {name: support_forward_search, config: ../ablations/support_forward_search.yaml,
       note: "whether forward search, which keeps a patch on its centre's side of a crease, helps"}
    - {name: boundary_spectral, config: ../ablations/boundary_spectral.yaml,
       note: "the spectral estimator on boundary groups too, instead of plane fits there"}
    - {name: aggregation_no_spatial, config: ../ablations/aggregation_no_spatial.yaml,
       note: "what eq. (6)'s spatial weight contributes to the aggregation"}
    - {name: aggregation_no_quality, config: ../ablations/aggregation_no_quality.yaml,
       note: "what a quality weight (the variance weight here) contributes at all"}
    - {name: aggregation_no_density, config: ../ablations/aggregation_no_density.yaml,
       note: "what the inverse-density weight contributes"}
    - {name: aggregation_quality_paper, config: ../ablations/aggregation_quality_paper.yaml,
       note: "eq. (7)'s shrinkage-quality weight against BM3D's inverse noise variance"}
    - {name: estimate_no_blend, config: ../ablations/estimate_no_blend.yaml,
       note: "what the SURE blend of each group's estimate towards the noisy coordinates buys"}
    - {name: phases_1, set: {pipeline.phases: 1},
       note: "what phase II (regrouping on the phase I output, Wiener) adds over phase I alone"}
    - {name: phase2_passes_2, set: {pipeline.phase2_passes: 2},
       note: "a second phase-II pass: regrouping, basis and Wiener oracle on the first pass's output"}
    - {name: group_1, set: {similarity.max_group: 1},
       note: "collaboration itself: groups of one patch, the paper's central claim"}
    - {name: group_4, set: {similarity.max_group: 4},
       note: "whether small groups (4 patches) already collaborate enough"}
    - {name: group_32, set: {similarity.max_group: 32, similarity.preselect: 64},
       note: "whether groups larger than the default 16 help"}
    - {name: mu_0.25, set: {similarity.mu: 0.25},
       note: "a tight similarity threshold μ = 0.25σ (eq. 4)"}
    - {name: mu_0.5, set: {similarity.mu: 0.5},
       note: "μ = 0.5σ"}
    - {name: mu_2, set: {similarity.mu: 2.0},
       note: "μ = 2σ"}
    - {name: mu_4, set: {similarity.mu: 4.0},
       note: "a loose μ = 4σ, where the group cap rather than μ limits the groups"}
    - {name: no_preselect, set: {similarity.preselect: 0},
       note: "aligning all window candidates by ICP instead of the 32 nearest by descriptor"}
render: false
