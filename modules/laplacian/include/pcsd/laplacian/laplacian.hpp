#pragma once
/// Discrete Laplace–Beltrami operators on a point set (Section 2.2): the spectral basis of a
/// collaborative patch is the set of first eigenvectors of S φ = λ A φ.
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace pcsd {

struct LaplacianOperator {
  Eigen::SparseMatrix<double> stiffness;  ///< S: symmetric positive semidefinite, S·1 = 0
  Eigen::VectorXd mass;                   ///< A = diag(mass) > 0; empty means A = I (the l2 inner product)
};

class Laplacian {
 public:
  static constexpr const char* stage_name = "laplacian";
  virtual ~Laplacian() = default;
  /// The operator on the points (3 × n, n ≥ 2).
  virtual LaplacianOperator build(const Eigen::Matrix3Xd& points) const = 0;
};

}  // namespace pcsd
