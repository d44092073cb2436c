#include "pcsd/pipeline/patch_descriptor.hpp"

#include "pcsd/core/geometry.hpp"
#include "pcsd/core/local_fit.hpp"
#include "pcsd/core/parallel.hpp"

#include <cmath>

namespace pcsd {

namespace {
double inverse_mad(std::vector<double> v) {
  const double m = median(v);
  for (double& x : v) x = std::abs(x - m);
  const double mad = median(std::move(v));
  return mad > 0.0 ? 1.0 / mad : 1.0;
}
}  // namespace

PatchDescriptor window_scales(const std::vector<PatchDescriptor>& descriptors, const std::vector<Neighbor>& window) {
  PatchDescriptor scale;
  std::vector<double> v(window.size());
  for (std::size_t k = 0; k < scale.size(); ++k) {
    for (std::size_t j = 0; j < window.size(); ++j) v[j] = descriptors[window[j].index][k];
    scale[k] = inverse_mad(v);
  }
  return scale;
}

std::vector<PatchDescriptor> patch_descriptors(const Points& points, const KdTree& tree, double r0, int threads,
                                               bool standardise) {
  std::vector<PatchDescriptor> d(points.size(), PatchDescriptor{});
  parallel_for(
      points.size(), threads,
      [&](std::size_t i) {
        std::vector<Neighbor> nn;
        tree.radius(points[i], r0, nn);
        if (nn.size() < 6) return;
        std::vector<Index> idx(nn.size());
        for (std::size_t j = 0; j < nn.size(); ++j) idx[j] = nn[j].index;
        LocalQuadric q;
        if (!fit_local_quadric(points, idx, {}, r0, 2, q)) return;
        double k1 = 0, k2 = 0, rms = 0;
        Vec3 d1, d2;
        q.curvature(k1, k2, d1, d2);
        for (const Index j : idx) rms += std::pow(q.residual(points[j]), 2);
        rms = std::sqrt(rms / static_cast<double>(idx.size()));
        const Vec3& ev = q.frame.eigenvalues;
        const double l1 = ev(0) > 0.0 ? ev(0) : 1.0;
        d[i] = {std::abs(0.5 * (k1 + k2)) * r0, k1 * k2 * r0 * r0, ev(1) / l1, ev(2) / l1, rms / r0};
      },
      256);
  if (!standardise) return d;
  // Robust standardisation: each dimension over its median absolute deviation.
  for (std::size_t k = 0; k < 5; ++k) {
    std::vector<double> v(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) v[i] = d[i][k];
    const double scale = inverse_mad(std::move(v));
    for (auto& x : d) x[k] *= scale;
  }
  return d;
}

}  // namespace pcsd
