#include "pcsd/aggregation/paper_weights.hpp"

#include <algorithm>
#include <cmath>

namespace pcsd {

double PaperWeights::weight(const EstimateInfo& e) const {
  if (params_.members == "reference" && !e.in_reference) return 0.0;
  double w = 1.0;
  if (params_.spatial) {
    const double sd = params_.sigma_d * e.patch_radius;
    w *= sd > 0.0 ? std::exp(-e.distance_to_centre * e.distance_to_centre / (sd * sd)) : 1.0;
  }
  if (params_.quality == "normal") w *= std::clamp(e.quality_normal, 0.0, 1.0);
  if (params_.quality == "product") w *= std::clamp(e.quality_product, 0.0, 1.0);
  if (params_.quality == "variance" && e.sigma > 0.0)
    w *= e.sigma * e.sigma / std::max(e.noise_variance, 1e-6 * e.sigma * e.sigma);
  if (params_.density) w /= std::max(1.0, e.density);
  return w;
}

}  // namespace pcsd
