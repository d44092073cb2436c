#pragma once
/// Discrete Laplace–Beltrami operators on a point set (Section 2.2): the spectral basis of a
/// collaborative patch is the set of first eigenvectors of S φ = λ A φ.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

namespace pcsd {

struct LaplacianOperator {
  Eigen::SparseMatrix<double> stiffness;  ///< S: symmetric positive semidefinite, S·1 = 0
  Eigen::VectorXd mass;                   ///< A = diag(mass) > 0; empty means A = I (the l2 inner product)
};

/// L = D − W for a symmetric weight matrix W with an empty diagonal, D = diag(W·1). Assembled in one
/// pass: inserting the diagonal into a compressed W entry by entry moves every later entry each time,
/// which is quadratic in the patch size (and dominated the run time on large collaborative patches).
inline Eigen::SparseMatrix<double> graph_laplacian(const Eigen::SparseMatrix<double>& W) {
  const Eigen::VectorXd degree = W * Eigen::VectorXd::Ones(W.cols());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(W.nonZeros() + W.cols()));
  for (Eigen::Index c = 0; c < W.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(W, c); it; ++it)
      t.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), -it.value());
  for (Eigen::Index i = 0; i < W.cols(); ++i) t.emplace_back(static_cast<int>(i), static_cast<int>(i), degree(i));
  Eigen::SparseMatrix<double> L(W.rows(), W.cols());
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

class Laplacian {
 public:
  static constexpr const char* stage_name = "laplacian";
  virtual ~Laplacian() = default;
  /// The operator on the points (3 × n, n ≥ 2).
  virtual LaplacianOperator build(const Eigen::Matrix3Xd& points) const = 0;
};

}  // namespace pcsd
