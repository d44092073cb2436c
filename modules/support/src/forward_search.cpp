#include "pcsd/support/forward_search.hpp"

#include "pcsd/core/random.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pcsd {
namespace {

using Row = Eigen::Matrix<double, 6, 1>;

/// Height-field regressors of a local-frame point: z̃ ≈ c·(1, x̃, ỹ, x̃², x̃ỹ, ỹ²), lengths in units of `h`.
Row regressors(const Eigen::Vector3d& p, double h) {
  const double u = p.x() / h, v = p.y() / h;
  Row r;
  r << 1.0, u, v, u * u, u * v, v * v;
  return r;
}

bool fit(const Eigen::Matrix3Xd& P, const std::vector<Eigen::Index>& idx, double h, Row& c) {
  if (idx.size() < 6) return false;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(idx.size()), 6);
  Eigen::VectorXd b(A.rows());
  for (std::size_t j = 0; j < idx.size(); ++j) {
    A.row(static_cast<Eigen::Index>(j)) = regressors(P.col(idx[j]), h).transpose();
    b(static_cast<Eigen::Index>(j)) = P(2, idx[j]) / h;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < 6) return false;
  c = qr.solve(b);
  return c.allFinite();
}

double residual(const Eigen::Matrix3Xd& P, Eigen::Index i, const Row& c, double h) {
  return std::abs(P(2, i) - h * regressors(P.col(i), h).dot(c));
}

}  // namespace

std::vector<Eigen::Index> ForwardSearch::select(const Eigen::Matrix3Xd& guide, const Eigen::Matrix3Xd& signal,
                                                Eigen::Index centre, double sigma) const {
  const Eigen::Matrix3Xd& P = params_.on == "signal" ? signal : guide;
  const Eigen::Index n = P.cols();
  std::vector<Eigen::Index> all(static_cast<std::size_t>(n));
  std::iota(all.begin(), all.end(), Eigen::Index{0});
  if (n < 12) return all;
  // Points by distance from the centre (on the guide, the less noisy geometry).
  std::vector<Eigen::Index> order = all;
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    const double da = (guide.col(a) - guide.col(centre)).squaredNorm(), db = (guide.col(b) - guide.col(centre)).squaredNorm();
    return da < db || (da == db && a < b);
  });
  const std::size_t m = std::min<std::size_t>(static_cast<std::size_t>(params_.initial), order.size());
  const std::vector<Eigen::Index> near(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(m));
  const double h = std::max(1e-300, (guide.col(near.back()) - guide.col(centre)).norm());

  // Robust start: the minimal subset whose exact fit has the least median squared residual over `near`.
  Rng rng(static_cast<std::uint64_t>(n) * 0x9E3779B9u + static_cast<std::uint64_t>(centre));
  Row best_fit = Row::Zero();
  double best_median = std::numeric_limits<double>::infinity();
  std::vector<double> r2(m);
  for (int trial = 0; trial < params_.trials; ++trial) {
    std::vector<Eigen::Index> subset;
    while (subset.size() < 6) {
      const Eigen::Index pick = near[rng.below(m)];
      if (std::find(subset.begin(), subset.end(), pick) == subset.end()) subset.push_back(pick);
    }
    Row c;
    if (!fit(P, subset, h, c)) continue;
    for (std::size_t j = 0; j < m; ++j) r2[j] = std::pow(residual(P, near[j], c, h), 2);
    std::nth_element(r2.begin(), r2.begin() + static_cast<std::ptrdiff_t>(m / 2), r2.end());
    if (r2[m / 2] < best_median) best_median = r2[m / 2], best_fit = c;
  }
  if (!std::isfinite(best_median)) return all;
  // Noise scale: σ on the noisy coordinates; on the guide, the LMedS scale (Rousseeuw) of the start.
  const double scale = params_.on == "signal" && sigma > 0.0
                           ? sigma
                           : 1.4826 * (1.0 + 5.0 / static_cast<double>(m - 6)) * std::sqrt(best_median);
  const double tau = params_.threshold * std::max(scale, 1e-12 * h);

  std::vector<char> in(static_cast<std::size_t>(n), 0);
  std::vector<Eigen::Index> support;
  for (const Eigen::Index i : near)
    if (residual(P, i, best_fit, h) <= tau) in[static_cast<std::size_t>(i)] = 1, support.push_back(i);
  // Grow: refit to the current set and admit every point that the fit explains; repeat until stable.
  for (int round = 0; round < 50; ++round) {
    Row c;
    if (!fit(P, support, h, c)) break;
    std::size_t added = 0;
    for (const Eigen::Index i : order)
      if (!in[static_cast<std::size_t>(i)] && residual(P, i, c, h) <= tau) in[static_cast<std::size_t>(i)] = 1, support.push_back(i), ++added;
    if (added == 0) break;
  }
  in[static_cast<std::size_t>(centre)] = 1;  // the seed is always estimated
  std::vector<Eigen::Index> out;
  for (Eigen::Index i = 0; i < n; ++i)
    if (in[static_cast<std::size_t>(i)]) out.push_back(i);
  return out.size() >= 6 ? out : all;
}

}  // namespace pcsd
