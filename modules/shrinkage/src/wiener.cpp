#include "pcsd/shrinkage/wiener.hpp"

#include "pcsd/core/error.hpp"

namespace pcsd {

Eigen::VectorXd WienerShrinkage::apply(const Eigen::VectorXd& noisy, const Eigen::VectorXd* oracle,
                                       const Eigen::VectorXd& sigma) const {
  PCSD_CHECK(oracle && oracle->size() == noisy.size(), "Wiener shrinkage needs the oracle's coefficients");
  PCSD_CHECK(sigma.size() == noisy.size(), "one noise level per coefficient");
  Eigen::VectorXd out = noisy;
  for (Eigen::Index k = params_.keep_first ? 1 : 0; k < out.size(); ++k) {
    const double den = (*oracle)(k);
    const double noise = params_.noise == "paper" ? (noisy(k) - den) * (noisy(k) - den) : sigma(k) * sigma(k);
    const double power = den * den + noise;
    out(k) = power > 0.0 ? den * den / power * noisy(k) : 0.0;  // eq. (10)
  }
  return out;
}

}  // namespace pcsd
