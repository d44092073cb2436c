#include "pcsd/metrics/noise.hpp"

#include "pcsd/core/error.hpp"
#include "pcsd/core/random.hpp"

#include <cmath>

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

Points add_outliers(const Points& clean, double sigma, double fraction, std::uint64_t seed) {
  Points out = add_gaussian_noise(clean, sigma, seed);
  BoundingBox box = BoundingBox::of(clean);
  const Vec3 margin = 0.1 * (box.max - box.min);
  box.min -= margin, box.max += margin;
  Rng rng(seed, 0x0071);  // a stream of its own, so the Gaussian part equals add_gaussian_noise's
  for (std::size_t i = 0; i < out.size(); ++i)
    if (rng.uniform() < fraction)
      out[i] = box.min + rng.uniform3().cwiseProduct(box.max - box.min);
  return out;
}

Points add_view_noise(const Points& clean, double sigma, const Vec3& view, double lateral, std::uint64_t seed) {
  PCSD_CHECK(view.norm() > 0.0, "the view direction must not be zero");
  const Vec3 v = view.normalized();
  const Vec3 a = (std::abs(v.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(v).normalized(), b = v.cross(a);
  Rng rng(seed);
  Points out(clean.size());
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const double along = rng.normal(), u = rng.normal(), w = rng.normal();
    out[i] = clean[i] + sigma * (along * v + lateral * (u * a + w * b));
  }
  return out;
}

}  // namespace pcsd
