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
    // The rotation's steps in units of the reference patch's extent: a spin about the normal of a
    // flat patch costs almost nothing, and this damping keeps it near its start. 3·10⁻⁴ is what the
    // matcher applied, before its steps were made unit-free, to models about 1 unit across at a few
    // thousand points, where every default was chosen (fandisk, Table-1 protocol: MSE within 0.7%).
    double rotation_damping = 3e-4;
    template <class V>
    void visit(V& v) {
      IcpSettings::visit(v);
      v("damping", damping, "Levenberg–Marquardt damping, relative to the mean diagonal (sliding planes)",
        config::between(0.0, 1.0));
      v("rotation_damping", rotation_damping, "extra damping of the rotation's steps, relative to the mean diagonal (spins on flat patches)",
        config::at_least(0.0));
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
