#pragma once
/// Shrinkage of the spectral coefficients of one coordinate function (eqs. 3–5 and 10).
#include <Eigen/Core>

namespace pcsd {

class Shrinkage {
 public:
  static constexpr const char* stage_name = "shrinkage";
  virtual ~Shrinkage() = default;
  /// Shrinks `noisy` (coefficients of the noisy function, eq. 3). `oracle` holds the coefficients of a
  /// previous estimate (phase II) or is null; `sigma` holds each coefficient's noise std (σ for an
  /// l2-orthonormal basis of distinct points; larger where a collaborative patch repeats points).
  virtual Eigen::VectorXd apply(const Eigen::VectorXd& noisy, const Eigen::VectorXd* oracle,
                                const Eigen::VectorXd& sigma) const = 0;
  /// Whether apply() needs the oracle (Wiener filtering does).
  virtual bool needs_oracle() const { return false; }
};

}  // namespace pcsd
