#include "pcsd/support/all_points.hpp"

#include <numeric>

namespace pcsd {

std::vector<Eigen::Index> AllPoints::select(const Eigen::Matrix3Xd& guide, const Eigen::Matrix3Xd&, Eigen::Index,
                                            double) const {
  std::vector<Eigen::Index> all(static_cast<std::size_t>(guide.cols()));
  std::iota(all.begin(), all.end(), Eigen::Index{0});
  return all;
}

}  // namespace pcsd
