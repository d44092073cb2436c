#pragma once
/// The bilateral filter of Fleishman, Drori & Cohen-Or (2003) on points: each point moves along its
/// (robustly estimated) normal by the bilateral average of its neighbours' heights over its tangent plane,
/// with a spatial kernel of width σ_c and a range kernel of width σ_s.
#include "pcsd/core/config.hpp"
#include "pcsd/core/denoiser.hpp"

#include <string>

namespace pcsd {

class BilateralDenoiser : public Denoiser {
 public:
  struct Params {
    double sigma_c = 2.0;
    double sigma_s = 1.0;
    int iterations = 1;
    double normal_radius = 2.0;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("sigma_c", sigma_c, "spatial kernel width, × the point spacing; neighbours within 2σ_c", positive());
      v("sigma_s", sigma_s, "range (height) kernel width, × the noise σ", positive());
      v("iterations", iterations, "times the filter is applied", between(1, 100));
      v("normal_radius", normal_radius,
        "normals from a Gaussian-weighted plane fit over this × σ_c, refitted once without outliers (robust normals)",
        positive());
    }
  };
  explicit BilateralDenoiser(const Params& params) : params_(params) {}
  Points denoise(const Cloud& noisy, const RunContext& context) const override;

 private:
  Params params_;
};

}  // namespace pcsd
