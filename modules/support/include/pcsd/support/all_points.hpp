#pragma once
/// The whole collaborative patch is the support.
#include "pcsd/support/support.hpp"

namespace pcsd {

class AllPoints : public SupportEstimator {
 public:
  struct Params {
    template <class V>
    void visit(V&) {}
  };
  explicit AllPoints(const Params&) {}
  std::vector<Eigen::Index> select(const Eigen::Matrix3Xd& guide, const Eigen::Matrix3Xd& signal, Eigen::Index centre,
                                   double sigma) const override;
};

}  // namespace pcsd
