#include "pcsd/laplacian/spectral_basis.hpp"

#include "pcsd/core/error.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <cmath>

namespace pcsd {
namespace {

// (M − sI)⁻¹ for Spectra's shift-invert mode. M is a Laplacian (positive semi-definite) and s < 0, so
// M − sI is positive definite and a sparse Cholesky factors it. Spectra's own SparseSymShiftSolve uses a
// general SparseLU, whose factorisation and solves took three quarters of a configs/paper.yaml run.
template <class Solver>
class CholeskyShiftSolve {
 public:
  using Scalar = double;
  explicit CholeskyShiftSolve(const Eigen::SparseMatrix<double>& m) : m_(m) {}
  Eigen::Index rows() const { return m_.rows(); }
  Eigen::Index cols() const { return m_.cols(); }
  void set_shift(double s) {
    Eigen::SparseMatrix<double> identity(m_.rows(), m_.cols());
    identity.setIdentity();
    solver_.compute(m_ - s * identity);
    if (solver_.info() != Eigen::Success) throw Error("sparse Cholesky failed on a shifted Laplacian");
  }
  void perform_op(const double* in, double* out) const {
    Eigen::Map<Eigen::VectorXd>(out, m_.rows()) = solver_.solve(Eigen::Map<const Eigen::VectorXd>(in, m_.rows()));
  }

 private:
  const Eigen::SparseMatrix<double>& m_;
  Solver solver_;
};

// Eigen's simplicial LDLᵀ is faster on small and medium patches (default config, ~400 points: 6.7 s
// against 10.2 s of spectral CPU on fandisk; 20K-point patches: about even); CHOLMOD's supernodal
// factorisation wins on the paper's largest collaborative patches (2.6-4.2·10⁴ points: 2.2x faster).
constexpr Eigen::Index kSupernodalFrom = 24000;

template <class Solver>
void shift_invert(const Eigen::SparseMatrix<double>& M, Eigen::Index k, SpectralBasis& basis) {
  // Shift-invert around a small negative shift: σ = 0 would be singular (constant null vector).
  const double scale = std::max(1e-300, M.diagonal().cwiseAbs().maxCoeff());
  CholeskyShiftSolve<Solver> opinv(M);
  const Eigen::Index ncv = std::min<Eigen::Index>(M.rows(), std::max<Eigen::Index>(2 * k + 1, 20));
  Spectra::SymEigsShiftSolver<CholeskyShiftSolve<Solver>> eigs(opinv, k, ncv, -1e-6 * scale);
  eigs.init();
  // At most 300 restarts: patches converge in 1-4, and in at most 99 on the survey's most unevenly
  // sampled models (camel, man, mannequin-devil at 1-4%). A patch that fails instead (its graph in
  // hundreds of components, eigenvalue 0 repeated beyond K) ran 1000 restarts, 4-10 s each on camel at 4%.
  eigs.compute(Spectra::SortRule::LargestMagn, 300, 1e-10, Spectra::SortRule::SmallestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful) throw Error("Spectra did not converge on a collaborative patch");
  basis.eigenvalues = eigs.eigenvalues();
  basis.vectors = eigs.eigenvectors();
}

}  // namespace

Eigen::VectorXd SpectralBasis::coefficients(const Eigen::VectorXd& f) const {
  if (mass.size() == 0) return vectors.transpose() * f;
  return vectors.transpose() * mass.cwiseProduct(f);
}

SpectralBasis spectral_basis(const LaplacianOperator& op, const SpectralSettings& settings) {
  const Eigen::Index n = op.stiffness.rows();
  PCSD_CHECK(n >= 2 && op.stiffness.cols() == n, "a Laplacian needs a square matrix on at least 2 points");
  PCSD_CHECK(op.mass.size() == 0 || op.mass.size() == n, "mass must have one entry per point");
  PCSD_CHECK(op.mass.size() == 0 || op.mass.minCoeff() > 0.0, "mass must be positive");
  // The basis is reconstructed through A^{-1/2}: a point with a vanishing mass (isolated in its patch)
  // would turn round-off in ψ into arbitrarily large values.
  if (op.mass.size() && op.mass.maxCoeff() > 1e8 * op.mass.minCoeff())
    throw Error("Laplacian mass spans more than 8 orders of magnitude (an isolated point?)");
  const Eigen::Index k = std::min<Eigen::Index>(settings.eigenvectors, n - 1);

  // With a diagonal mass, S φ = λ A φ is the standard problem M ψ = λ ψ for M = A^{-1/2} S A^{-1/2},
  // ψ = A^{1/2} φ; so one symmetric solver serves both inner products.
  Eigen::SparseMatrix<double> M = op.stiffness;
  Eigen::VectorXd inv_sqrt_mass;
  if (op.mass.size()) {
    inv_sqrt_mass = op.mass.cwiseSqrt().cwiseInverse();
    M = inv_sqrt_mass.asDiagonal() * M * inv_sqrt_mass.asDiagonal();
  }
  SpectralBasis basis;
  basis.mass = op.mass;
  // A dense solve costs O(n³) whatever K; shift-invert Lanczos on a 2K + 1 subspace costs a few times
  // 2K + 1 solves with the factor and reorthogonalisations of length n. On noisy samples of a curved
  // patch (pcsd_bench_stages' Eigensolver benchmarks) the two cost the same at n ≈ 55, 105 and 175 for
  // K = 10, 30 and 60; at K = 30 and n = 192 dense Eigen took 6.9 ms and Spectra 1.5 ms.
  if (static_cast<double>(n) <= settings.dense_per_eigenvector * static_cast<double>(k)) {
    const Eigen::MatrixXd dense = Eigen::MatrixXd(M);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(dense);
    if (eig.info() != Eigen::Success) throw Error("dense eigensolver failed on a collaborative patch");
    basis.eigenvalues = eig.eigenvalues().head(k);
    basis.vectors = eig.eigenvectors().leftCols(k);
  } else if (n < kSupernodalFrom) {
    shift_invert<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>>(M, k, basis);
  } else {
    shift_invert<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>>(M, k, basis);
  }
  if (op.mass.size()) basis.vectors = inv_sqrt_mass.asDiagonal() * basis.vectors;
  if (op.mass.size() && settings.inner_product == "l2") {
    // The same span, orthonormal in l2: coefficients Φᵀf, and white noise stays white.
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis.vectors);
    basis.vectors = qr.householderQ() * Eigen::MatrixXd::Identity(n, k);
    basis.mass.resize(0);
  }
  if (!basis.vectors.allFinite()) throw Error("eigensolver returned non-finite vectors");
  return basis;
}

}  // namespace pcsd
