#include "pcsd/pipeline/coefficient_noise.hpp"

#include "pcsd/core/error.hpp"

#include <algorithm>

namespace pcsd {

Eigen::Matrix3Xd coefficient_noise(const SpectralBasis& basis, const std::vector<Index>& source,
                                   const std::vector<std::size_t>& member, const std::vector<Mat3>& rotation,
                                   const Mat3& E, double sigma) {
  PCSD_CHECK(source.size() == static_cast<std::size_t>(basis.vectors.rows()) && member.size() == source.size(),
             "one source and member per basis row");
  std::vector<Index> order(source);
  std::sort(order.begin(), order.end());
  order.erase(std::unique(order.begin(), order.end()), order.end());
  std::vector<std::size_t> slot(source.size());
  for (std::size_t c = 0; c < source.size(); ++c)
    slot[c] = static_cast<std::size_t>(std::lower_bound(order.begin(), order.end(), source[c]) - order.begin());
  std::vector<Mat3> mix(rotation.size());  // R_jᵀ E: maps a local coordinate's noise back to the source's
  for (std::size_t j = 0; j < rotation.size(); ++j) mix[j] = rotation[j].transpose() * E;
  const Eigen::Index K = basis.vectors.cols();
  Eigen::Matrix3Xd out(3, K);
  std::vector<Mat3> acc(order.size());
  for (Eigen::Index k = 0; k < K; ++k) {
    std::fill(acc.begin(), acc.end(), Mat3::Zero());
    for (std::size_t c = 0; c < source.size(); ++c) {
      const Eigen::Index ci = static_cast<Eigen::Index>(c);
      const double w = basis.vectors(ci, k) * (basis.mass.size() ? basis.mass(ci) : 1.0);
      acc[slot[c]] += w * mix[member[c]];
    }
    Vec3 var = Vec3::Zero();
    for (const Mat3& a : acc) var += a.colwise().squaredNorm().transpose();
    out.col(k) = sigma * var.cwiseSqrt();
  }
  return out;
}

double estimate_noise_variance(const SpectralBasis& basis, const Eigen::VectorXd& gain,
                               const Eigen::VectorXd& coefficient_sigma) {
  PCSD_CHECK(gain.size() == basis.vectors.cols() && coefficient_sigma.size() == gain.size(),
             "one gain and one noise level per eigenvector");
  const Eigen::ArrayXd g2s2 = gain.array().square() * coefficient_sigma.array().square();
  return (basis.vectors.colwise().squaredNorm().transpose().array() * g2s2).sum() /
         static_cast<double>(basis.vectors.rows());
}

double estimate_noise_trace(const SpectralBasis& basis, const Eigen::VectorXd& gain,
                            const Eigen::VectorXd& coefficient_sigma) {
  PCSD_CHECK(gain.size() == basis.vectors.cols() && coefficient_sigma.size() == gain.size(),
             "one gain and one noise level per eigenvector");
  return (basis.vectors.colwise().squaredNorm().transpose().array() * gain.array() *
          coefficient_sigma.array().square())
      .sum();
}

double sure_blend(double residual_sq, double trace_c, double trace_hc) {
  if (!(residual_sq > 0.0)) return 1.0;
  return std::clamp((trace_c - trace_hc) / residual_sq, 0.0, 1.0);
}

}  // namespace pcsd
