#pragma once
/// The per-point weighted mean of all estimates (Algorithm 1, steps 8 and 16), with the weight sums that
/// the effective sample size (eq. 9) needs.
#include "pcsd/core/error.hpp"
#include "pcsd/core/types.hpp"

#include <vector>

namespace pcsd {

class WeightedMean {
 public:
  explicit WeightedMean(std::size_t n) : sum_x_(n, Vec3::Zero()), sum_w_(n, 0.0), sum_w2_(n, 0.0) {}
  /// Adds one estimate of point i with weight w ≥ 0.
  void add(Index i, const Vec3& x, double w) {
    PCSD_CHECK(w >= 0.0 && std::isfinite(w), "aggregation weights must be finite and non-negative");
    sum_x_[i] += w * x;
    sum_w_[i] += w;
    sum_w2_[i] += w * w;
  }
  /// Σ_j w_ij x_ij / Σ_j w_ij per point (the weights normalised to sum to one); points without any
  /// weight take `fallback`'s value. `without` receives how many did.
  Points result(const Points& fallback, std::size_t* without = nullptr) const {
    Points out(sum_x_.size());
    std::size_t none = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (sum_w_[i] > 0.0) {
        out[i] = sum_x_[i] / sum_w_[i];
      } else {
        out[i] = fallback[i];
        ++none;
      }
    }
    if (without) *without = none;
    return out;
  }
  const std::vector<double>& weight_sum() const { return sum_w_; }
  const std::vector<double>& weight_sq_sum() const { return sum_w2_; }

 private:
  Points sum_x_;
  std::vector<double> sum_w_, sum_w2_;
};

}  // namespace pcsd
