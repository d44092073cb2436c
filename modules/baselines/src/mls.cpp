#include "pcsd/baselines/mls.hpp"

#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/parallel.hpp"

#include <Eigen/Dense>

#include <atomic>
#include <cmath>

namespace pcsd {
namespace {

/// One MLS projection of every point onto the surface fitted around it.
Points project_once(const Points& points, const MlsDenoiser::Params& p, double radius, int threads,
                    std::size_t& unchanged) {
  const KdTree tree(points);
  Points out(points.size());
  std::vector<char> kept(points.size(), 0);
  parallel_for(
      points.size(), threads,
      [&](std::size_t i) {
        const Vec3& x = points[i];
        thread_local std::vector<Neighbor> nn;
        if (p.neighbourhood == "knn") tree.knn(x, static_cast<std::size_t>(p.k), nn);
        else tree.radius(x, radius, nn);
        out[i] = x;
        if (nn.size() < 3) {
          kept[i] = 1;
          return;
        }
        const double h = p.neighbourhood == "knn" ? std::sqrt(nn.back().dist2) : radius;
        if (!(h > 0.0)) {
          kept[i] = 1;
          return;
        }
        std::vector<Index> idx(nn.size());
        std::vector<double> w(nn.size());
        for (std::size_t j = 0; j < nn.size(); ++j) {
          idx[j] = nn[j].index;
          w[j] = std::exp(-nn[j].dist2 / (h * h));
        }
        const Frame f = principal_frame(points, idx, w);
        const Vec3 e1 = f.axes.col(0), e2 = f.axes.col(1), n = f.axes.col(2);
        const Vec3 local = x - f.centroid;
        // Order 1: the local plane through the weighted centroid.
        Vec3 projected = x - local.dot(n) * n;
        if (p.order == 2 && nn.size() >= 6) {
          // Weighted least squares height field w(u, v) in units of h (for conditioning).
          Eigen::MatrixXd A(static_cast<Eigen::Index>(nn.size()), 6);
          Eigen::VectorXd b(A.rows());
          for (std::size_t j = 0; j < nn.size(); ++j) {
            const Vec3 d = (points[idx[j]] - f.centroid) / h;
            const double u = d.dot(e1), v = d.dot(e2), sw = std::sqrt(w[j]);
            A.row(static_cast<Eigen::Index>(j)) << sw, sw * u, sw * v, sw * u * u, sw * u * v, sw * v * v;
            b(static_cast<Eigen::Index>(j)) = sw * d.dot(n);
          }
          const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
          if (qr.rank() == 6) {
            const Eigen::VectorXd c = qr.solve(b);
            const double u = local.dot(e1) / h, v = local.dot(e2) / h;
            const double height = c(0) + c(1) * u + c(2) * v + c(3) * u * u + c(4) * u * v + c(5) * v * v;
            const Vec3 q = f.centroid + h * (u * e1 + v * e2 + height * n);
            // A fit that shoots off the neighbourhood is not trusted; the plane is.
            if (q.allFinite() && (q - x).norm() <= h) projected = q;
          }
        }
        if (projected.allFinite()) out[i] = projected;
        else kept[i] = 1;
      },
      64);
  for (char k : kept) unchanged += static_cast<std::size_t>(k);
  return out;
}

}  // namespace

Points MlsDenoiser::denoise(const Cloud& noisy, const RunContext& context) const {
  Points current = noisy.points;
  if (current.size() < 3) return current;
  double radius = params_.radius;
  if (params_.radius_units == "spacing") {
    const KdTree tree(current);
    const double spacing = median_spacing(current, tree, context.threads);
    radius *= spacing;
    if (context.summary) context.summary->set("mls.spacing", spacing);
  }
  if (!(radius > 0.0)) return current;  // every point coincides: nothing to fit
  std::size_t unchanged = 0;
  {
    StageTimer timer(context.summary, "mls");
    for (int it = 0; it < params_.iterations; ++it) {
      unchanged = 0;
      current = project_once(current, params_, radius, context.threads, unchanged);
    }
  }
  if (context.summary) {
    if (params_.neighbourhood == "radius") context.summary->set("mls.radius", radius);
    context.summary->set("mls.unchanged_points", static_cast<long long>(unchanged));
  }
  return current;
}

}  // namespace pcsd
