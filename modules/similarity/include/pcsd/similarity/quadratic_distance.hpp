#pragma once
/// ICP minimising the quadratic approximant of the squared distance to the reference surface
/// (Pottmann & Hofer 2003; Mitra et al. 2004), the distance of the paper's eq. (1).
#include "pcsd/similarity/icp.hpp"
#include "pcsd/similarity/patch_matcher.hpp"

namespace pcsd {

class QuadraticDistanceMatcher : public PatchMatcher {
 public:
  struct Params : IcpSettings {
    double damping = 1e-6;
    template <class V>
    void visit(V& v) {
      IcpSettings::visit(v);
      v("damping", damping, "Levenberg–Marquardt damping, relative to the mean diagonal (sliding planes)",
        config::between(0.0, 1.0));
    }
  };
  explicit QuadraticDistanceMatcher(const Params& params) : params_(params) {}

  std::unique_ptr<CloudModel> prepare_cloud(const Points& cloud, const KdTree& tree, double sigma,
                                            int threads) const override;
  std::unique_ptr<Reference> prepare(const CloudModel& model, const std::vector<Index>& reference) const override;
  Alignment align(const CloudModel& model, const Reference& reference, const std::vector<Index>& candidate,
                  double give_up_above) const override;

 private:
  Params params_;
};

}  // namespace pcsd
