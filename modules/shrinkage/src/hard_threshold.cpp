#include "pcsd/shrinkage/hard_threshold.hpp"

#include <cmath>

namespace pcsd {

Eigen::VectorXd HardThreshold::apply(const Eigen::VectorXd& noisy, const Eigen::VectorXd*, double sigma) const {
  const double tau = params_.lambda * sigma;
  Eigen::VectorXd out = noisy;
  for (Eigen::Index k = params_.keep_first ? 1 : 0; k < out.size(); ++k)
    if (std::abs(out(k)) < tau) out(k) = 0.0;  // eq. (5): kept when |f_k| ≥ τ
  return out;
}

}  // namespace pcsd
