#include "pcsd/sampling/register.hpp"

#include "pcsd/core/registry.hpp"
#include "pcsd/sampling/ess.hpp"
#include "pcsd/sampling/fps.hpp"

namespace pcsd {

void register_samplers() {
  registry<SeedSampler>().add<FarthestPointSampler>("fps", "farthest point sampling, by count or by coverage");
  registry<SeedSampler>().add<EffectiveSampleSizeSampler>("ess", "seeds where the effective sample size (eq. 9) is low");
}

}  // namespace pcsd
