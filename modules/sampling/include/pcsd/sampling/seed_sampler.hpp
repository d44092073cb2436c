#pragma once
/// Seed sampling: which points centre a collaborative group (Section 2.2, "Patch construction").
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/types.hpp"

#include <cstdint>
#include <vector>

namespace pcsd {

/// What a sampler sees: the cloud the patches live on and the coverage reached so far.
struct SeedState {
  const Points& points;
  const KdTree& tree;
  double patch_radius;                       ///< r0, absolute units (eq. 8)
  const std::vector<Index>& seeds;           ///< seeds already processed, in order
  const std::vector<double>& weight_sum;     ///< Σ_j w_ij per point over processed groups
  const std::vector<double>& weight_sq_sum;  ///< Σ_j w_ij² per point (for N_eff, eq. 9)
  std::uint64_t seed;                        ///< random seed of the run
  int threads;
};

class SeedSampler {
 public:
  static constexpr const char* stage_name = "sampling";
  virtual ~SeedSampler() = default;
  /// The next batch of seeds, given what has been processed; empty when sampling is complete. The
  /// pipeline calls it until it returns an empty batch (a sampler that needs no feedback returns all
  /// its seeds in the first batch).
  virtual std::vector<Index> next(const SeedState& state) const = 0;
};

}  // namespace pcsd
