#pragma once
/// Seeding by the effective sample size of each point's estimator weights (eq. 9):
/// N_eff(x_i) = (Σ_j w_ij)² / Σ_j w_ij². Read (method notes §1): C = {x : N_eff(x) ≥ median}, the well
/// covered points; the next seed is the point farthest from C, so seeds go where coverage is poor.
/// Seeds come in batches (FPS-spread among the candidates), each batch processed before the next is
/// chosen; it stops at `count` seeds or when every point reaches N_eff ≥ `target`.
#include "pcsd/core/config.hpp"
#include "pcsd/sampling/seed_sampler.hpp"

namespace pcsd {

class EffectiveSampleSizeSampler : public SeedSampler {
 public:
  struct Params {
    int count = 0;
    double target = 3.0;
    int batch = 64;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("count", count, "seeds at most (the paper's P); 0 = until every point reaches `target`", at_least(0));
      v("target", target, "N_eff (eq. 9) every point should reach", positive());
      v("batch", batch, "seeds chosen per round; a round's groups are processed before the next round",
        between(1, 100000));
    }
  };
  explicit EffectiveSampleSizeSampler(const Params& params) : params_(params) {}
  std::vector<Index> next(const SeedState& state) const override;

 private:
  Params params_;
};

}  // namespace pcsd
