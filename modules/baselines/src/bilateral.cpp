#include "pcsd/baselines/bilateral.hpp"

#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/parallel.hpp"

#include <cmath>

namespace pcsd {

Points BilateralDenoiser::denoise(const Cloud& noisy, const RunContext& context) const {
  Points current = noisy.points;
  if (current.size() < 3) return current;
  const double sigma_c = params_.sigma_c * [&] {
    const KdTree tree(current);
    return median_spacing(current, tree, context.threads);
  }();
  if (!(sigma_c > 0.0)) return current;
  // Without a noise level, the range kernel scales with the spatial one.
  const double sigma_s = params_.sigma_s * (context.sigma > 0.0 ? context.sigma : 0.25 * sigma_c);
  for (int it = 0; it < params_.iterations; ++it) {
    const KdTree tree(current);
    Points next(current.size());
    parallel_for(
        current.size(), context.threads,
        [&](std::size_t i) {
          const Vec3& p = current[i];
          next[i] = p;
          std::vector<Neighbor> nn;
          // Robust normal: a Gaussian-weighted plane, refitted without points far from the first one.
          tree.radius(p, params_.normal_radius * sigma_c, nn);
          if (nn.size() < 3) return;
          std::vector<Index> idx(nn.size());
          std::vector<double> w(nn.size());
          const double sn = params_.normal_radius * sigma_c;
          for (std::size_t j = 0; j < nn.size(); ++j) idx[j] = nn[j].index, w[j] = std::exp(-nn[j].dist2 / (sn * sn));
          Frame f = principal_frame(current, idx, w);
          for (std::size_t j = 0; j < nn.size(); ++j) {
            const double r = (current[idx[j]] - f.centroid).dot(f.axes.col(2)) / (2.0 * sigma_s);
            w[j] *= r * r < 1.0 ? (1.0 - r * r) * (1.0 - r * r) : 0.0;
          }
          f = principal_frame(current, idx, w);
          const Vec3 n = f.axes.col(2);
          if (!n.allFinite()) return;
          // The bilateral height average (Fleishman et al. 2003, Algorithm 1) over the 2σ_c neighbourhood.
          tree.radius(p, 2.0 * sigma_c, nn);
          double sum = 0.0, norm = 0.0;
          for (const Neighbor& q : nn) {
            const double h = n.dot(current[q.index] - p);
            const double wc = std::exp(-q.dist2 / (2.0 * sigma_c * sigma_c));
            const double ws = std::exp(-h * h / (2.0 * sigma_s * sigma_s));
            sum += wc * ws * h;
            norm += wc * ws;
          }
          if (norm > 0.0) next[i] = p + (sum / norm) * n;
        },
        64);
    current.swap(next);
  }
  return current;
}

}  // namespace pcsd
