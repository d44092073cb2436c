#include "pcsd/pipeline/coefficient_noise.hpp"

#include <algorithm>

namespace pcsd {

Eigen::Matrix3Xd coefficient_noise(const SpectralBasis& basis, const std::vector<Member>& group, const Mat3& E,
                                   double sigma) {
  std::vector<Index> sources;
  for (const Member& m : group) sources.insert(sources.end(), m.points.begin(), m.points.end());
  std::vector<Index> order(sources);
  std::sort(order.begin(), order.end());
  order.erase(std::unique(order.begin(), order.end()), order.end());
  std::vector<std::size_t> slot(sources.size());
  for (std::size_t c = 0; c < sources.size(); ++c)
    slot[c] = static_cast<std::size_t>(std::lower_bound(order.begin(), order.end(), sources[c]) - order.begin());
  std::vector<Mat3> mix(group.size());  // R_jᵀ E: columns map a local coordinate's noise to the source's
  std::vector<std::size_t> member_of(sources.size());
  for (std::size_t j = 0, c = 0; j < group.size(); ++j) {
    mix[j] = group[j].transform.R.transpose() * E;
    for (std::size_t i = 0; i < group[j].points.size(); ++i) member_of[c++] = j;
  }
  const Eigen::Index K = basis.vectors.cols();
  Eigen::Matrix3Xd out(3, K);
  std::vector<Mat3> acc(order.size());
  for (Eigen::Index k = 0; k < K; ++k) {
    std::fill(acc.begin(), acc.end(), Mat3::Zero());
    for (std::size_t c = 0; c < sources.size(); ++c) {
      const Eigen::Index ci = static_cast<Eigen::Index>(c);
      const double w = basis.vectors(ci, k) * (basis.mass.size() ? basis.mass(ci) : 1.0);
      acc[slot[c]] += w * mix[member_of[c]];
    }
    Vec3 var = Vec3::Zero();
    for (const Mat3& a : acc) var += a.colwise().squaredNorm().transpose();
    out.col(k) = sigma * var.cwiseSqrt();
  }
  return out;
}


}  // namespace pcsd
