#include "pcsd/similarity/register.hpp"

#include "pcsd/core/registry.hpp"
#include "pcsd/similarity/ceres_point_to_plane.hpp"
#include "pcsd/similarity/quadratic_distance.hpp"

namespace pcsd {

void register_matchers() {
  registry<PatchMatcher>().add<QuadraticDistanceMatcher>(
      "quadratic_distance", "ICP on the Pottmann–Hofer quadratic squared-distance approximant (eq. 1)");
  registry<PatchMatcher>().add<CeresPointToPlaneMatcher>(
      "ceres_point_to_plane", "point-to-plane ICP solved by Ceres, with a robust loss");
}

}  // namespace pcsd
