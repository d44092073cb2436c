#pragma once
/// Support estimation (Section 2.1): the region of a collaborative patch that its spectral basis is built
/// on, so that the basis lives on one smooth piece of surface and does not cross creases.
#include <Eigen/Core>

#include <vector>

namespace pcsd {

class SupportEstimator {
 public:
  static constexpr const char* stage_name = "support";
  virtual ~SupportEstimator() = default;
  /// Columns of the collaborative patch (in its local frame, z̃ normal) to keep; `guide` is the geometry
  /// the group was matched on, `signal` the noisy coordinates, `centre` the seed's column (always kept),
  /// `sigma` the noise std. Returned sorted.
  virtual std::vector<Eigen::Index> select(const Eigen::Matrix3Xd& guide, const Eigen::Matrix3Xd& signal,
                                           Eigen::Index centre, double sigma) const = 0;
};

}  // namespace pcsd
