#pragma once
/// Collaborative Wiener filtering (eq. 10): each noisy coefficient is scaled by
/// c_den² / (c_den² + N), with c_den the oracle's (phase-I) coefficient and N the noise power:
/// (c_orig − c_den)² as in the paper, or σ² as in BM3D.
#include "pcsd/core/config.hpp"
#include "pcsd/shrinkage/shrinkage.hpp"

#include <string>

namespace pcsd {

class WienerShrinkage : public Shrinkage {
 public:
  struct Params {
    std::string noise = "sigma";
    bool keep_first = true;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("noise", noise, "noise power: `paper` (c_orig − c_den)² (eq. 10), or `sigma` σ_k² (BM3D)",
        one_of({"paper", "sigma"}));
      v("keep_first", keep_first, "never shrink the first (lowest-frequency) coefficient");
    }
  };
  explicit WienerShrinkage(const Params& params) : params_(params) {}
  Eigen::VectorXd apply(const Eigen::VectorXd& noisy, const Eigen::VectorXd* oracle,
                        const Eigen::VectorXd& sigma) const override;
  bool needs_oracle() const override { return true; }

 private:
  Params params_;
};

}  // namespace pcsd
