#pragma once
/// Point-cloud non-local means, as in the paper's comparison: each point's height over its local plane is
/// replaced by the average of the heights of points in a search window whose patches look alike, weighted
/// by exp(−‖D_p − D_q‖² / h²), D a rotation-invariant descriptor (mean height in concentric rings of the
/// patch over its tangent plane; cf. Digne 2012, Yoshizawa et al. 2006).
#include "pcsd/core/config.hpp"
#include "pcsd/core/denoiser.hpp"

namespace pcsd {

class NlmDenoiser : public Denoiser {
 public:
  struct Params {
    double radius = 2.5;
    double search = 6.0;
    double h = 1.0;
    int rings = 4;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("radius", radius, "patch radius (local plane and descriptor), × the point spacing", positive());
      v("search", search, "search window radius, × the point spacing", positive());
      v("h", h, "filtering parameter, × the noise σ (per ring of the descriptor)", positive());
      v("rings", rings, "concentric rings of the descriptor", between(1, 32));
    }
  };
  explicit NlmDenoiser(const Params& params) : params_(params) {}
  Points denoise(const Cloud& noisy, const RunContext& context) const override;

 private:
  Params params_;
};

}  // namespace pcsd
