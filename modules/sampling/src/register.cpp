#include "pcsd/sampling/register.hpp"

#include "pcsd/core/registry.hpp"
#include "pcsd/sampling/fps.hpp"

namespace pcsd {

void register_samplers() {
  registry<SeedSampler>().add<FarthestPointSampler>("fps", "farthest point sampling, by count or by coverage");
}

}  // namespace pcsd
