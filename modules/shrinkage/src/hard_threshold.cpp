#include "pcsd/shrinkage/hard_threshold.hpp"

#include "pcsd/core/error.hpp"

#include <cmath>

namespace pcsd {

Eigen::VectorXd HardThreshold::apply(const Eigen::VectorXd& noisy, const Eigen::VectorXd*,
                                     const Eigen::VectorXd& sigma) const {
  PCSD_CHECK(sigma.size() == noisy.size(), "one noise level per coefficient");
  Eigen::VectorXd out = noisy;
  for (Eigen::Index k = params_.keep_first ? 1 : 0; k < out.size(); ++k)
    if (std::abs(out(k)) < params_.lambda * sigma(k)) out(k) = 0.0;  // eq. (5): kept when |f_k| ≥ τ
  return out;
}

}  // namespace pcsd
