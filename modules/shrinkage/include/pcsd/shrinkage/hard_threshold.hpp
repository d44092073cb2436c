#pragma once
/// Collaborative hard shrinkage (eqs. 4–5): coefficients below τ = λσ are zeroed.
#include "pcsd/core/config.hpp"
#include "pcsd/shrinkage/shrinkage.hpp"

namespace pcsd {

class HardThreshold : public Shrinkage {
 public:
  struct Params {
    double lambda = 2.7;
    bool keep_first = true;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("lambda", lambda, "τ_k = λσ_k, σ_k the noise std of coefficient k (BM3D's λ_3D = 2.7)", non_negative());
      v("keep_first", keep_first, "never threshold the first (lowest-frequency) coefficient");
    }
  };
  explicit HardThreshold(const Params& params) : params_(params) {}
  Eigen::VectorXd apply(const Eigen::VectorXd& noisy, const Eigen::VectorXd* oracle,
                        const Eigen::VectorXd& sigma) const override;

 private:
  Params params_;
};

}  // namespace pcsd
