#pragma once
/// The paper's aggregation weight (Section 2.2, "Averaging estimators"): the product of a Gaussian of
/// the distance to the member patch's centre (eq. 6), a quality factor — the shrinkage quality of eq. (7),
/// or BM3D's σ² over the estimate's noise variance — and the inverse local density in the collaborative
/// patch; each factor can be switched off.
#include "pcsd/aggregation/aggregation.hpp"
#include "pcsd/core/config.hpp"

#include <string>

namespace pcsd {

class PaperWeights : public Aggregation {
 public:
  struct Params {
    bool spatial = true;
    double sigma_d = 0.5;
    std::string quality = "variance";
    bool density = true;
    std::string members = "all";
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("spatial", spatial, "eq. (6): exp(−‖x_i − x_j‖² / σ_D²), x_j the member patch's centre");
      v("sigma_d", sigma_d, "σ_D as a multiple of the patch radius r0", positive());
      v("quality", quality,
        "eq. (7), ‖S(f)‖ / ‖f‖ of the group: of the `normal` coordinate function, the `product` over all "
        "three; `variance`: σ² over the estimate's noise variance (BM3D's aggregation weight); or `none`",
        one_of({"normal", "product", "variance", "none"}));
      v("density", density, "divide by the number of collaborative-patch points near the point");
      v("members", members, "`all`: every member's points receive estimates (the paper); `reference`: only "
        "the reference patch's", one_of({"all", "reference"}));
    }
  };
  explicit PaperWeights(const Params& params) : params_(params) {}
  double weight(const EstimateInfo& e) const override;

 private:
  Params params_;
};

}  // namespace pcsd
