#include "pcsd/baselines/register.hpp"

#include "pcsd/baselines/mls.hpp"
#include "pcsd/core/registry.hpp"

namespace pcsd {

void register_baselines() {
  auto& r = registry<Denoiser>();
  r.add<MlsDenoiser>("mls", "moving least squares: local plane + quadratic height fit, projection");
}

}  // namespace pcsd
