#pragma once
/// Point-to-plane ICP whose inner least-squares problem is solved by Ceres: angle-axis and translation
/// parameter blocks, an AutoDiff residual nᵀ(R p + t − q) against the reference patch's normals, an
/// optional robust loss, and an outer loop that re-associates correspondences (Ceres does not).
#include "pcsd/similarity/icp.hpp"
#include "pcsd/similarity/patch_matcher.hpp"

namespace pcsd {

class CeresPointToPlaneMatcher : public PatchMatcher {
 public:
  struct Params : IcpSettings {
    std::string loss = "huber";
    double loss_scale = 2.0;
    int solver_iterations = 10;
    template <class V>
    void visit(V& v) {
      using namespace config;
      IcpSettings::visit(v);
      v("loss", loss, "robust loss of the point-to-plane residuals", one_of({"none", "huber", "cauchy"}));
      v("loss_scale", loss_scale, "scale of the robust loss, × σ", positive());
      v("solver_iterations", solver_iterations, "Ceres iterations per correspondence update", between(1, 100));
    }
  };
  explicit CeresPointToPlaneMatcher(const Params& params) : params_(params) {}

  std::unique_ptr<CloudModel> prepare_cloud(const Points& cloud, const KdTree& tree, double sigma,
                                            int threads) const override;
  std::unique_ptr<Reference> prepare(const CloudModel& model, const std::vector<Index>& reference) const override;
  Alignment align(const CloudModel& model, const Reference& reference, const std::vector<Index>& candidate,
                  double give_up_above) const override;

 private:
  Params params_;
};

}  // namespace pcsd
