#include "pcsd/metrics/noise.hpp"

#include "pcsd/core/random.hpp"

namespace pcsd {

Points add_gaussian_noise(const Points& clean, double sigma, std::uint64_t seed) {
  Rng rng(seed);
  Points out(clean.size());
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const double x = rng.normal(), y = rng.normal(), z = rng.normal();
    out[i] = clean[i] + sigma * Vec3(x, y, z);
  }
  return out;
}

}  // namespace pcsd
