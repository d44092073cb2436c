#pragma once
/// Forward search (Fleishman, Cohen-Or & Silva 2005, robust moving least squares): a robust start by
/// least median of squares over random minimal subsets near the centre, then growth by residual —
/// every point within `threshold`·σ of the surface fitted to the current set joins, the surface is
/// refitted, until none joins. The result is the smooth region holding the centre.
#include "pcsd/core/config.hpp"
#include "pcsd/support/support.hpp"

#include <string>

namespace pcsd {

class ForwardSearch : public SupportEstimator {
 public:
  struct Params {
    int initial = 24;
    int trials = 40;
    double threshold = 2.5;
    std::string on = "signal";
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("initial", initial, "points nearest the centre that the robust start is chosen from", between(8, 100000));
      v("trials", trials, "random minimal subsets tried by least median of squares", between(1, 10000));
      v("threshold", threshold, "a point joins when its residual is below this × the noise scale", positive());
      v("on", on,
        "`signal`: fit the noisy coordinates, noise scale σ; `guide`: fit the guide geometry, noise scale from "
        "the robust start",
        one_of({"signal", "guide"}));
    }
  };
  explicit ForwardSearch(const Params& params) : params_(params) {}
  std::vector<Eigen::Index> select(const Eigen::Matrix3Xd& guide, const Eigen::Matrix3Xd& signal, Eigen::Index centre,
                                   double sigma) const override;

 private:
  Params params_;
};

}  // namespace pcsd
