#include <algorithm>
#include "pcsd/laplacian/knn_graph.hpp"
#include "pcsd/laplacian/spectral_basis.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

using namespace pcsd;

namespace {
Eigen::Matrix3Xd as_cols(const Points& p) {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = p[i];
  return m;
}
}  // namespace

TEST_CASE("the eigensolver helper: dense and Spectra agree, A-orthonormal, never shift 0", "[laplacian]") {
  const Points p = test::noisy(test::sphere(400, 1.0, 3), 0.01, 4);
  LaplacianOperator op = KnnGraphLaplacian(KnnGraphLaplacian::Params{}).build(as_cols(p));
  for (const bool with_mass : {false, true}) {
    if (with_mass) op.mass = Eigen::VectorXd::LinSpaced(400, 0.5, 2.0);
    SpectralSettings dense, sparse;
    dense.eigenvectors = sparse.eigenvectors = 20;
    dense.dense_per_eigenvector = 1000;
    sparse.dense_per_eigenvector = 0;
    const SpectralBasis a = spectral_basis(op, dense), b = spectral_basis(op, sparse);
    REQUIRE(a.vectors.cols() == 20);
    REQUIRE(b.vectors.cols() == 20);
    CHECK((a.eigenvalues - b.eigenvalues).cwiseAbs().maxCoeff() < 1e-7);
    CHECK(a.eigenvalues(0) == Approx(0.0).margin(1e-9));
    const Eigen::VectorXd A = with_mass ? op.mass : Eigen::VectorXd::Ones(400);
    const Eigen::MatrixXd gram = b.vectors.transpose() * A.asDiagonal() * b.vectors;
    CHECK((gram - Eigen::MatrixXd::Identity(20, 20)).cwiseAbs().maxCoeff() < 1e-8);
    // The first eigenvector is constant (the null space of S, in either inner product).
    const Eigen::VectorXd phi0 = b.vectors.col(0);
    CHECK((phi0.array() - phi0.mean()).abs().maxCoeff() < 1e-6);
    // Each dense eigenvector matches its Spectra twin up to sign (eigenvalues 1..19 are simple here).
    for (int k = 1; k < 6; ++k) CHECK(std::abs(a.vectors.col(k).dot(A.asDiagonal() * b.vectors.col(k))) == Approx(1.0).epsilon(1e-5));
  }
  SpectralSettings all;
  all.eigenvectors = 1000;
  CHECK(spectral_basis(op, all).vectors.cols() == 399);  // K < n
}

TEST_CASE("the eigensolver helper's large-patch factorisation (CHOLMOD) finds a grid graph's spectrum", "[laplacian]") {
  // The m × m grid graph: eigenvalues (2 − 2cos(πi/m)) + (2 − 2cos(πj/m)). 25600 points is above the
  // size where the helper switches from Eigen's simplicial to CHOLMOD's supernodal Cholesky.
  constexpr int m = 160;
  std::vector<Eigen::Triplet<double>> t;
  auto id = [](int i, int j) { return i * m + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      if (i + 1 < m) t.emplace_back(id(i, j), id(i + 1, j), 1.0), t.emplace_back(id(i + 1, j), id(i, j), 1.0);
      if (j + 1 < m) t.emplace_back(id(i, j), id(i, j + 1), 1.0), t.emplace_back(id(i, j + 1), id(i, j), 1.0);
    }
  Eigen::SparseMatrix<double> W(m * m, m * m);
  W.setFromTriplets(t.begin(), t.end());
  LaplacianOperator op{graph_laplacian(W), {}};
  std::vector<double> want;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) want.push_back(4.0 - 2.0 * std::cos(3.14159265358979323846 * i / m) - 2.0 * std::cos(3.14159265358979323846 * j / m));
  std::sort(want.begin(), want.end());
  SpectralSettings settings;
  settings.eigenvectors = 6;
  const SpectralBasis b = spectral_basis(op, settings);
  REQUIRE(b.eigenvalues.size() == 6);
  for (int k = 0; k < 6; ++k) CHECK(b.eigenvalues(k) == Approx(want[static_cast<std::size_t>(k)]).margin(1e-9));
  CHECK((b.vectors.transpose() * b.vectors - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff() < 1e-8);
}
