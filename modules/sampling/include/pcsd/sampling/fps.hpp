#pragma once
/// Farthest point sampling (Gonzalez 1985): each seed is the point farthest from the seeds so far, which
/// spreads patches uniformly (Section 2.2, "Patch construction").
#include "pcsd/core/config.hpp"
#include "pcsd/sampling/seed_sampler.hpp"

namespace pcsd {

class FarthestPointSampler : public SeedSampler {
 public:
  struct Params {
    int count = 0;
    int coverage = 3;
    double block = 0.0;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("count", count, "number of seeds (the paper's P = 400); 0 = as many as `coverage` needs", at_least(0));
      v("coverage", coverage,
        "with count = 0: add seeds until every point lies in at least this many patches (or in as many as it "
        "has neighbours within r0)",
        between(1, 1000));
      v("block", block,
        "with count = 0 and block > 0: sample each cell of a grid of this size (× r0) on its own, so the "
        "seeds do not depend on the rest of the cloud (what tiled runs need); 0 = one FPS over the cloud",
        at_least(0.0));
    }
  };
  explicit FarthestPointSampler(const Params& params) : params_(params) {}
  /// All seeds in one batch, in FPS order (the first one chosen by the run's seed).
  std::vector<Index> next(const SeedState& state) const override;

 private:
  Params params_;
};

}  // namespace pcsd
