#include "pcsd/baselines/nlm.hpp"

#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/parallel.hpp"

#include <cmath>

namespace pcsd {

Points NlmDenoiser::denoise(const Cloud& noisy, const RunContext& context) const {
  const Points& pts = noisy.points;
  const std::size_t n = pts.size();
  if (n < 3) return pts;
  const KdTree tree(pts);
  const double spacing = median_spacing(pts, tree, context.threads);
  if (!(spacing > 0.0)) return pts;
  const double r = params_.radius * spacing, search = params_.search * spacing;
  const double h = params_.h * (context.sigma > 0.0 ? context.sigma : 0.25 * r);
  const int rings = params_.rings;

  // Per point: plane (centroid, normal), its own height over it, and the ring descriptor.
  std::vector<Vec3> normal(n, Vec3::UnitZ()), centroid(pts);
  std::vector<double> height(n, 0.0);
  std::vector<double> desc(n * static_cast<std::size_t>(rings), 0.0);
  parallel_for(
      n, context.threads,
      [&](std::size_t i) {
        std::vector<Neighbor> nn;
        tree.radius(pts[i], r, nn);
        if (nn.size() < 3) return;
        std::vector<Index> idx(nn.size());
        std::vector<double> w(nn.size());
        for (std::size_t j = 0; j < nn.size(); ++j) idx[j] = nn[j].index, w[j] = std::exp(-nn[j].dist2 / (r * r));
        const Frame f = principal_frame(pts, idx, w);
        if (!f.axes.allFinite()) return;
        normal[i] = f.axes.col(2);
        centroid[i] = f.centroid;
        height[i] = normal[i].dot(pts[i] - f.centroid);
        std::vector<double> count(static_cast<std::size_t>(rings), 0.0);
        for (const Index j : idx) {
          const Vec3 d = pts[j] - pts[i];
          const double hz = normal[i].dot(pts[j] - f.centroid);
          const double radial = (d - d.dot(normal[i]) * normal[i]).norm();
          const auto ring = std::min<std::size_t>(static_cast<std::size_t>(radial / r * rings), static_cast<std::size_t>(rings - 1));
          desc[i * static_cast<std::size_t>(rings) + ring] += hz;
          count[ring] += 1.0;
        }
        for (int k = 0; k < rings; ++k)
          if (count[static_cast<std::size_t>(k)] > 0) desc[i * static_cast<std::size_t>(rings) + static_cast<std::size_t>(k)] /= count[static_cast<std::size_t>(k)];
      },
      64);
  Points out(pts);
  parallel_for(
      n, context.threads,
      [&](std::size_t i) {
        std::vector<Neighbor> nn;
        tree.radius(pts[i], search, nn);
        double sum = 0.0, norm = 0.0;
        for (const Neighbor& q : nn) {
          const std::size_t j = q.index;
          // Heights and descriptors are signed along each point's own normal: orient q's like p's.
          const double s = normal[i].dot(normal[j]) < 0.0 ? -1.0 : 1.0;
          double d2 = 0.0;
          for (int k = 0; k < rings; ++k) {
            const double d = desc[i * static_cast<std::size_t>(rings) + static_cast<std::size_t>(k)] -
                             s * desc[j * static_cast<std::size_t>(rings) + static_cast<std::size_t>(k)];
            d2 += d * d;
          }
          const double w = std::exp(-d2 / (static_cast<double>(rings) * h * h));
          sum += w * s * height[j];
          norm += w;
        }
        if (norm > 0.0) out[i] = pts[i] - (height[i] - sum / norm) * normal[i];
      },
      64);
  return out;
}

}  // namespace pcsd
