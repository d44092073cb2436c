#include "pcsd/aggregation/register.hpp"

#include "pcsd/aggregation/paper_weights.hpp"
#include "pcsd/core/registry.hpp"

namespace pcsd {

void register_aggregations() {
  registry<Aggregation>().add<PaperWeights>("paper", "eq. (6) × a quality weight (BM3D's inverse noise variance, or eq. (7)) × inverse density, each switchable");
}

}  // namespace pcsd
