#include "pcsd/support/register.hpp"

#include "pcsd/core/registry.hpp"
#include "pcsd/support/all_points.hpp"
#include "pcsd/support/forward_search.hpp"

namespace pcsd {

void register_supports() {
  registry<SupportEstimator>().add<AllPoints>("all", "the whole collaborative patch");
  registry<SupportEstimator>().add<ForwardSearch>("forward_search", "Fleishman et al. 2005 forward search: the smooth region holding the centre");
}

}  // namespace pcsd
