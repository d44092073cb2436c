#pragma once
/// The first K eigenvectors of a Laplacian, S φ = λ A φ, orthonormal in the A inner product.
#include "pcsd/core/config.hpp"
#include "pcsd/laplacian/laplacian.hpp"

#include <Eigen/Core>

#include <string>

namespace pcsd {

/// Settings of the basis, in the `laplacian` section beside the operator's own parameters.
struct SpectralSettings {
  int eigenvectors = 30;
  double dense_per_eigenvector = 3.5;
  std::string inner_product = "mass";
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("inner_product", inner_product,
      "coefficients (eq. 3) in the operator's `mass` inner product (ΦᵀAf), or `l2` (the basis re-orthonormalised "
      "in l2; the paper's stated choice); the same for operators without a mass",
      one_of({"mass", "l2"}));
    v("eigenvectors", eigenvectors, "K, the number of eigenvectors kept (paper: ≤ 100; capped at n − 1)",
      at_least(1));
    v("dense_per_eigenvector", dense_per_eigenvector,
      "patches of at most this many points per eigenvector (× K) use dense Eigen, larger ones Spectra "
      "shift-invert (the two cost the same at about 3.5 K points)",
      at_least(0));
  }
};

struct SpectralBasis {
  Eigen::VectorXd eigenvalues;  ///< ascending
  Eigen::MatrixXd vectors;      ///< n × K, columns orthonormal in the A inner product (ΦᵀAΦ = I)
  Eigen::VectorXd mass;         ///< A's diagonal (empty: A = I)
  /// Coefficients of f (eq. 3): Φᵀ A f.
  Eigen::VectorXd coefficients(const Eigen::VectorXd& f) const;
};

/// Solves for the first min(K, n − 1) eigenpairs; throws pcsd::Error when the solver fails.
SpectralBasis spectral_basis(const LaplacianOperator& op, const SpectralSettings& settings);

}  // namespace pcsd
