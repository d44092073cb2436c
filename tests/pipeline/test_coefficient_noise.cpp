#include "pcsd/core/random.hpp"
#include "pcsd/laplacian/belkin.hpp"
#include "pcsd/laplacian/knn_graph.hpp"
#include "pcsd/pipeline/coefficient_noise.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

using namespace pcsd;

namespace {
/// 150 points of a slightly noisy unit plane, as the columns of a matrix (a collaborative patch).
Eigen::Matrix3Xd noisy_plane_patch(std::uint64_t seed) {
  const Points p = test::noisy(test::plane(150, 1.0, seed), 0.002, seed + 1);
  Eigen::Matrix3Xd pts(3, 150);
  for (int i = 0; i < 150; ++i) pts.col(i) = p[static_cast<std::size_t>(i)];
  return pts;
}

/// The first K eigenvectors of the kNN-graph Laplacian of noisy_plane_patch(seed) (an l2-orthonormal basis).
SpectralBasis knn_plane_basis(std::uint64_t seed, int K) {
  SpectralSettings s;
  s.eigenvectors = K;
  return spectral_basis(KnnGraphLaplacian(KnnGraphLaplacian::Params{}).build(noisy_plane_patch(seed)), s);
}

/// The mean of stat(f̂, e) over 4000 draws of white noise e of std σ, f̂ = Φ (g ⊙ coefficients(e)).
template <class Stat>
double mean_over_white_noise(const SpectralBasis& basis, const Eigen::VectorXd& gain, double sigma,
                             std::uint64_t seed, Stat stat) {
  Rng rng(seed);
  const Eigen::Index n = basis.vectors.rows();
  double sum = 0.0;
  const int draws = 4000;
  for (int t = 0; t < draws; ++t) {
    Eigen::VectorXd e(n);
    for (Eigen::Index i = 0; i < n; ++i) e(i) = sigma * rng.normal();
    sum += stat(Eigen::VectorXd(basis.vectors * (gain.array() * basis.coefficients(e).array()).matrix()), e);
  }
  return sum / draws;
}
}  // namespace

TEST_CASE("coefficient noise: σ for distinct points, more where members repeat points", "[pipeline]") {
  const Points p = test::plane(100, 1.0, 1);
  std::vector<Index> idx(100);
  for (Index i = 0; i < 100; ++i) idx[i] = i;
  const Mat3 E = Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  auto basis_of = [&](std::size_t copies) {
    Eigen::Matrix3Xd pts(3, static_cast<Eigen::Index>(100 * copies));
    for (std::size_t c = 0; c < copies; ++c)
      for (Index i = 0; i < 100; ++i) pts.col(static_cast<Eigen::Index>(c * 100 + i)) = p[i] + 1e-3 * c * Vec3::UnitZ();
    SpectralSettings s;
    s.eigenvectors = 10;
    return spectral_basis(KnnGraphLaplacian(KnnGraphLaplacian::Params{}).build(pts), s);
  };
  const double sigma = 0.3;
  std::vector<Index> src1(idx), src2(idx);
  src2.insert(src2.end(), idx.begin(), idx.end());
  const std::vector<std::size_t> mem1(100, 0);
  std::vector<std::size_t> mem2(200, 0);
  std::fill(mem2.begin() + 100, mem2.end(), 1);
  const Mat3 I = Mat3::Identity();
  const Eigen::Matrix3Xd one = coefficient_noise(basis_of(1), src1, mem1, {I}, E, sigma);
  CHECK((one.array() - sigma).abs().maxCoeff() < 1e-12);  // an orthonormal basis keeps white noise white
  // Two copies of the same points: the constant eigenvector's coefficient adds both copies' noise.
  const RigidTransform turned{Eigen::AngleAxisd(0.5, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero()};
  const Eigen::Matrix3Xd two = coefficient_noise(basis_of(2), src2, mem2, {I, I}, E, sigma);
  CHECK(two(0, 0) == Approx(sigma * std::sqrt(2.0)).epsilon(1e-9));
  CHECK((two.array() >= sigma - 1e-12).all());
  // A rotated copy's noise is mixed between coordinates, so it correlates less: between σ and σ√2.
  const Eigen::Matrix3Xd mixed = coefficient_noise(basis_of(2), src2, mem2, {I, turned.R}, I, sigma);
  CHECK(mixed(0, 0) < two(0, 0) - 1e-3);
  CHECK(mixed(2, 0) == Approx(sigma * std::sqrt(2.0)).epsilon(1e-9));  // rotation about z leaves z alone
}

TEST_CASE("coefficient noise matches the empirical spread of white noise's coefficients in a mass basis", "[pipeline]") {
  const Eigen::Matrix3Xd pts = noisy_plane_patch(3);
  SpectralSettings s;
  s.eigenvectors = 12;
  const SpectralBasis basis = spectral_basis(BelkinLaplacian(BelkinLaplacian::Params{}).build(pts), s);
  REQUIRE(basis.mass.size() == 150);
  std::vector<Index> src(150);
  for (Index i = 0; i < 150; ++i) src[i] = i;
  const double sigma = 0.5;
  const Eigen::Matrix3Xd predicted = coefficient_noise(basis, src, std::vector<std::size_t>(150, 0), {Mat3::Identity()},
                                                       Mat3::Identity(), sigma);
  Rng rng(9);
  Eigen::VectorXd sum2 = Eigen::VectorXd::Zero(12);
  const int draws = 4000;
  for (int t = 0; t < draws; ++t) {
    Eigen::VectorXd e(150);
    for (int i = 0; i < 150; ++i) e(i) = sigma * rng.normal();
    sum2 += basis.coefficients(e).cwiseAbs2();
  }
  for (int k = 0; k < 12; ++k) CHECK(std::sqrt(sum2(k) / draws) == Approx(predicted(2, k)).epsilon(0.05));
}

TEST_CASE("the estimate's noise variance matches the empirical variance of a shrunk white-noise function", "[pipeline]") {
  const Eigen::Matrix3Xd pts = noisy_plane_patch(5);
  SpectralSettings s;
  s.eigenvectors = 12;
  std::vector<Index> src(150);
  for (Index i = 0; i < 150; ++i) src[i] = i;
  const double sigma = 0.5;
  Eigen::VectorXd gain(12);
  gain << 1, 1, 1, 1, 0.8, 0.5, 0.5, 0.2, 0, 0, 0, 0;  // fixed gains: the estimate is linear in the noise
  for (const bool mass : {false, true}) {
    const SpectralBasis basis =
        mass ? spectral_basis(BelkinLaplacian(BelkinLaplacian::Params{}).build(pts), s)
             : spectral_basis(KnnGraphLaplacian(KnnGraphLaplacian::Params{}).build(pts), s);
    const Eigen::Matrix3Xd coeff_sigma = coefficient_noise(basis, src, std::vector<std::size_t>(150, 0),
                                                           {Mat3::Identity()}, Mat3::Identity(), sigma);
    const double predicted = estimate_noise_variance(basis, gain, coeff_sigma.row(2).transpose());
    const double empirical = mean_over_white_noise(
        basis, gain, sigma, 11, [](const Eigen::VectorXd& f_hat, const Eigen::VectorXd&) { return f_hat.squaredNorm() / 150.0; });
    CHECK(empirical == Approx(predicted).epsilon(0.05));
    // Keeping every coefficient of an l2-orthonormal basis: K σ² / n.
    if (!mass) CHECK(estimate_noise_variance(basis, Eigen::VectorXd::Ones(12), coeff_sigma.row(2).transpose()) ==
                     Approx(12 * sigma * sigma / 150));
  }
}

TEST_CASE("the estimate's noise trace is the covariance of the estimate with the noise (Stein's divergence term)", "[pipeline]") {
  const SpectralBasis basis = knn_plane_basis(7, 12);
  const double sigma = 0.5;
  Eigen::VectorXd gain(12);
  gain << 1, 1, 1, 0.9, 0.7, 0.5, 0.5, 0.3, 0.1, 0, 0, 0;
  const Eigen::VectorXd coeff_sigma = Eigen::VectorXd::Constant(12, sigma);
  const double empirical = mean_over_white_noise(
      basis, gain, sigma, 13, [](const Eigen::VectorXd& f_hat, const Eigen::VectorXd& e) { return f_hat.dot(e); });
  CHECK(estimate_noise_trace(basis, gain, coeff_sigma) == Approx(sigma * sigma * gain.sum()));
  CHECK(empirical == Approx(estimate_noise_trace(basis, gain, coeff_sigma)).epsilon(0.06));
}

TEST_CASE("the SURE blend keeps an unbiased estimate and pulls a biased one back as far as the oracle would", "[pipeline]") {
  const Eigen::Matrix3Xd pts = noisy_plane_patch(9);  // the basis's points
  const SpectralBasis basis = knn_plane_basis(9, 10);
  const double sigma = 0.01;
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(10);
  const double trace_hc = estimate_noise_trace(basis, ones, Eigen::VectorXd::Constant(10, sigma));
  Rng rng(17);
  auto blend_of = [&](const Eigen::VectorXd& signal, double* oracle) {
    Eigen::VectorXd f = signal;
    for (int i = 0; i < 150; ++i) f(i) += sigma * rng.normal();
    const Eigen::VectorXd f_hat = basis.vectors * basis.coefficients(f);  // the projection on 10 eigenvectors
    const Eigen::VectorXd step = f_hat - f;
    *oracle = std::clamp((signal - f).dot(step) / step.squaredNorm(), 0.0, 1.0);
    return sure_blend(step.squaredNorm(), 150 * sigma * sigma, trace_hc);
  };
  double oracle = 0.0;
  // A smooth signal the basis holds: the full estimate is kept.
  const Eigen::VectorXd smooth = 0.05 * basis.vectors.col(1) + 0.03 * basis.vectors.col(4);
  CHECK(blend_of(smooth, &oracle) > 0.8);
  CHECK(oracle > 0.8);
  // Fine detail of a few σ, which 10 eigenvectors cannot follow: most of the noisy function is kept.
  Eigen::VectorXd detail(150);
  for (int i = 0; i < 150; ++i) detail(i) = 3 * sigma * std::sin(40.0 * pts(0, i)) * std::cos(37.0 * pts(1, i));
  const double alpha = blend_of(detail, &oracle);
  CHECK(alpha < 0.4);
  CHECK(alpha == Approx(oracle).margin(0.1));
  CHECK(sure_blend(0.0, 1.0, 0.5) == 1.0);
  CHECK(sure_blend(1.0, 0.5, 1.0) == 0.0);  // the estimate removed less noise than it added: none of it
}
