#pragma once
/// The collaborative spectral denoiser (Algorithm 1): a pilot estimate, then phase I (groups matched on
/// the pilot, hard thresholding of the noisy coordinates) and phase II (groups matched on the phase-I
/// output, Wiener filtering with phase I as the oracle).
///
/// YAML: its sections sit at the root of a run config (or inside `pilot:` when it is itself a pilot):
///   pipeline:    {phases}
///   pilot:       {type: <denoiser>, …}
///   sampling, patch, similarity, support, boundary, estimate, laplacian, aggregation:  shared by both phases
///   phase1:, phase2:  per-phase `shrinkage` (defaults hard_threshold / wiener) and overrides of any
///                     shared section (merged key by key; a different `type:` replaces the section)
#include "pcsd/aggregation/aggregation.hpp"
#include "pcsd/core/denoiser.hpp"
#include "pcsd/core/registry.hpp"
#include "pcsd/laplacian/spectral_basis.hpp"
#include "pcsd/sampling/seed_sampler.hpp"
#include "pcsd/shrinkage/shrinkage.hpp"
#include "pcsd/similarity/patch_matcher.hpp"
#include "pcsd/support/support.hpp"

#include <array>
#include <set>
#include <string>

namespace pcsd {

struct PipelineSettings {
  int phases = 2;
  int phase2_passes = 1;
  double thin = 1.0;
  int thin_min_points = 30000;
  double outliers = 0.0;
  template <class V>
  void visit(V& v) {
    v("phases", phases, "1: phase I (hard thresholding) only; 2: phase I then phase II (Wiener)", config::between(1, 2));
    v("phase2_passes", phase2_passes,
      "how many times phase II runs; each pass after the first groups, builds its basis and takes its Wiener "
      "oracle on the previous pass's output (1: the paper; like the phase2 section, unused with phases: 1)",
      config::between(1, 8));
    v("thin", thin,
      "if > 0 and the point spacing is below thin × σ (dense scans), the method runs on a random subset with "
      "that spacing and every other point is projected onto a quadric fitted to the denoised subset; the "
      "pilot and phase-I stages are then the subset's; 0: every point takes part (the paper)",
      config::at_least(0.0));
    v("thin_min_points", thin_min_points,
      "the subset keeps at least this many points (a coarse subset loses the shape: fandisk's 6475 vertices at "
      "4% noise thinned to 1400 points doubled the MSE; mesh clouds of 1.3-2.6e4 vertices lost 4-26% to a 1e4 floor)",
      config::at_least(1));
    v("outliers", outliers,
      "if > 0, stray measurements are moved onto the surface after the last phase: an output point that no "
      "sound local fit of its 16 nearest holds (within this × σ, within a fit's support, or under 30° from "
      "it) is moved onto the nearest such fit (project_outliers). No patch moves such a point: with 1% "
      "uniform outliers on fandisk at 1% they held 96% of the output's squared error. 6 takes it to "
      "2.7e-5 from 3.0e-4; but on nearly clean CAD models (0.1% noise) it moves vertices of long triangles "
      "(cheese +28%, couplingdown +5% and +20% on two seeds), so it is off unless a cloud has strays; 0: off (the paper)",
      config::at_least(0.0));
  }
};

/// Patches P_i = points within r0 of the seed (eq. 8).
struct PatchSettings {
  double radius = 2.5;
  std::string radius_units = "spacing";
  int min_points = 16;
  std::string sparse = "grow";
  int max_points = 0;
  std::string shared = "all";
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("radius", radius, "r0 of eq. (8)", positive());
    v("radius_units", radius_units, "`spacing`: × the median point spacing; `absolute`: model units",
      one_of({"spacing", "absolute"}));
    v("min_points", min_points, "the fewest points a patch is used with", between(3, 100000));
    v("sparse", sparse,
      "a patch with fewer than min_points points within r0: `grow` it to the min_points nearest points (r0 "
      "adapts to sparse regions); `skip` it (a fixed r0, the paper), leaving its points to other patches",
      one_of({"grow", "skip"}));
    v("max_points", max_points,
      "a patch with more than this many points within r0 is its max_points nearest (r0 adapts to dense "
      "regions of an unevenly sampled cloud, whose groups otherwise reach 10⁴ points); 0: no cap (the paper)",
      at_least(0));
    v("shared", shared,
      "a point that several members' patches hold: `all`: one column of the collaborative patch per member "
      "(the paper); `once`: only the first member's (the seed, then members by patch distance)",
      one_of({"all", "once"}));
  }
};

/// Collaborative groups (eq. 2): shared keys of the `similarity` section.
struct GroupSettings {
  int window = 200;
  double mu = 1.0;
  std::string mu_units = "sigma";
  int max_group = 16;
  int preselect = 32;
  std::string descriptor_scale = "cloud";
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("window", window, "W: candidates are the patches centred at the W nearest points of the seed", at_least(1));
    v("preselect", preselect,
      "if > 0, only this many window candidates — those whose rotation-invariant patch descriptor (curvatures, "
      "PCA shape, fit residual) is closest to the reference's — are aligned by ICP",
      at_least(0));
    v("descriptor_scale", descriptor_scale,
      "what the descriptor's dimensions are standardised over (their median absolute deviation): the whole "
      "`cloud`, or each group's `window` of candidates (the same in any tile that holds the window: tiled runs)",
      one_of({"cloud", "window"}));
    v("mu", mu, "μ of eq. (2): members have patch distance < μ", positive());
    v("mu_units", mu_units, "`sigma`: μ × the noise σ; `absolute`: model units", one_of({"sigma", "absolute"}));
    v("max_group", max_group, "group size cap, best first (1 = no collaboration)", at_least(1));
  }
};

/// Boundary handling (Section 2.2): groups whose seed lies on the surface's boundary.
struct BoundarySettings {
  std::string estimator = "linear";
  double max_gap = 150.0;
  double min_offset = 0.25;
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("estimator", estimator, "`linear`: a plane fit replaces the spectral estimator there (the paper); `spectral`: no special case",
      one_of({"linear", "spectral"}));
    v("max_gap", max_gap, "a seed is on the boundary when its patch leaves an angular gap wider than this (degrees)…",
      between(30.0, 360.0));
    v("min_offset", min_offset, "…and its patch's centroid lies farther than this × r0 from it (tangentially)",
      between(0.0, 1.0));
  }
};

/// What a group's estimate is before aggregation.
struct EstimateSettings {
  std::string blend = "sure";
  template <class V>
  void visit(V& v) {
    v("blend", blend,
      "`sure`: each group's estimate f̂ of each coordinate is pulled back towards the noisy f, to "
      "f + α(f̂ − f) with the α ∈ [0, 1] that minimises Stein's unbiased risk estimate, so that groups whose "
      "basis cannot follow the shape (coarse models, low noise) do not smooth it away; `none`: f̂ as is",
      config::one_of({"none", "sure"}));
  }
};

/// Everything one phase uses.
struct PhaseStages {
  StageSpec<SeedSampler> sampling{"fps"};
  PatchSettings patch;
  StageWith<GroupSettings, PatchMatcher> similarity{"quadratic_distance"};
  StageSpec<SupportEstimator> support{"all"};
  BoundarySettings boundary;
  EstimateSettings estimate;
  StageWith<SpectralSettings, Laplacian> laplacian{"knn_graph"};
  StageSpec<Aggregation> aggregation{"paper"};
  StageSpec<Shrinkage> shrinkage;
};

struct CollaborativeParams {
  PipelineSettings pipeline;
  StageSpec<Denoiser> pilot{"mls"};
  std::array<PhaseStages, 2> phases;  ///< effective settings of phase I and phase II

  /// Reads the sections from `section` (keys in `extra` belong to the caller) and validates them.
  static CollaborativeParams parse(const config::Section& section, const std::vector<const char*>& extra = {});
  /// The resolved sections, shared ones at the top and per-phase ones under phase1 / phase2.
  YAML::Node to_yaml() const;

 private:
  PhaseStages shared_;          ///< the root-level sections as written (resolved)
  std::array<std::set<std::string>, 2> overridden_;  ///< which sections each phase overrides
};

class CollaborativeDenoiser : public Denoiser {
 public:
  explicit CollaborativeDenoiser(CollaborativeParams params);
  Points denoise(const Cloud& noisy, const RunContext& context) const override;
  /// Measures the spacings on the whole cloud; the reach adds up what each stage reads around a point
  /// (the pilot's; per phase, the groups' windows and patches and the seeding blocks; the projection of a
  /// dense cloud's other points). Needs seeds that do not depend on the rest of the cloud (sampling: fps
  /// with block > 0).
  double prepare_tiles(const Cloud& cloud, RunContext& context, std::string& why) const override;
  /// Registers "pcsd" in registry<Denoiser>() (its parameters are sections, so it has a custom entry).
  static void register_denoiser();

 private:
  /// Pilot, phase I and phase II on `noisy`, whose noise σ (ctx.sigma) and spacing are known.
  Points run(const Cloud& noisy, const RunContext& ctx, double spacing) const;
  /// pipeline.outliers: the output's isolated points moved onto the surface their neighbours fit.
  Points project_strays(Points out, const RunContext& ctx) const;
  /// The share of a cloud of `points` points at this spacing and σ that a dense cloud runs on (1: all).
  double subset_fraction(double spacing, double sigma, std::size_t points) const;
  static std::vector<Index> subset(const Cloud& cloud, double keep, std::uint64_t seed);
  static constexpr std::size_t kProjectionPoints = 16;  ///< per projection fit: as many as a grown sparse patch
  CollaborativeParams params_;
};

}  // namespace pcsd
