#include "pcsd/baselines/mls.hpp"

#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/local_fit.hpp"
#include "pcsd/core/parallel.hpp"

#include <atomic>
#include <cmath>

namespace pcsd {
namespace {

/// One MLS projection of every point onto the surface fitted around it.
Points project_once(const Points& points, const MlsDenoiser::Params& p, double radius, double sigma, int threads,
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
        LocalQuadric fit;
        if (!fit_local_quadric(points, idx, w, h, p.order, fit)) {
          kept[i] = 1;
          return;
        }
        if (p.robust > 0.0 && sigma > 0.0) {
          constexpr int kReweightings = 3;
          // The cut is robust × σ, unless the first fit's own residual scale is over twice σ: then the
          // shape departs from a quadric by more than the noise (a coarse model, or a σ given below the
          // misfit), and a cut at a few σ discards most of the neighbourhood and leaves a degenerate fit
          // (cow at 0.1% noise: the pilot at 3.2× the input's MSE with the true σ given, 11.7× with σ/2).
          std::vector<double> r(idx.size());
          for (std::size_t j = 0; j < idx.size(); ++j) r[j] = std::abs(fit.residual(points[idx[j]]));
          const double cut = p.robust * std::max(sigma, 0.5 * 1.4826 * median(std::move(r)));
          std::vector<double> rw(w.size());
          for (int it = 0; it < kReweightings; ++it) {
            for (std::size_t j = 0; j < idx.size(); ++j) {
              rw[j] = tukey_biweight(fit.residual(points[idx[j]]) / cut, w[j]);
            }
            LocalQuadric refit;
            if (!fit_local_quadric(points, idx, rw, h, p.order, refit)) break;
            fit = refit;
          }
        }
        Vec3 projected = fit.project(x);
        // A height field that shoots off the neighbourhood is not trusted; its plane is.
        if (!projected.allFinite() || (projected - x).norm() > h) {
          fit.quadric = false;
          projected = fit.project(x);
        }
        if (projected.allFinite()) out[i] = projected;
        else kept[i] = 1;
      },
      64);
  for (char k : kept) unchanged += static_cast<std::size_t>(k);
  return out;
}

}  // namespace

double MlsDenoiser::radius(double spacing, double sigma) const {
  if (params_.radius_units == "absolute") return params_.radius;
  // Error² ≈ bias (∝ h⁴) + variance (∝ σ² s² / h²) is smallest for h ∝ s (σ/s)^(1/3); the constant was
  // fitted over eight CGAL models and four noise levels (log residual ±0.2).
  if (params_.radius_units == "auto" && sigma > 0.0 && spacing > 0.0) return params_.radius * spacing * std::cbrt(sigma / spacing);
  return params_.radius * spacing;
}

double MlsDenoiser::prepare_tiles(const Cloud& cloud, RunContext& context, std::string& why) const {
  if (params_.neighbourhood != "radius") {
    why = "mls.neighbourhood: `knn` has no fixed reach; use `radius`";
    return -1.0;
  }
  if (!(context.spacing > 0.0)) {
    const KdTree tree(cloud.points);
    context.spacing = median_spacing(cloud.points, tree, context.threads);
  }
  return params_.iterations * radius(context.spacing, context.sigma);
}

Points MlsDenoiser::denoise(const Cloud& noisy, const RunContext& context) const {
  Points current = noisy.points;
  if (current.size() < 3) return current;
  double spacing = context.spacing;
  if (params_.radius_units != "absolute" && !(spacing > 0.0)) {
    const KdTree tree(current);
    spacing = median_spacing(current, tree, context.threads);
  }
  if (context.summary && params_.radius_units != "absolute") context.summary->set("mls.spacing", spacing);
  const double radius = this->radius(spacing, context.sigma);
  if (!(radius > 0.0)) return current;  // every point coincides: nothing to fit
  std::size_t unchanged = 0;
  {
    StageTimer timer(context.summary, "mls");
    for (int it = 0; it < params_.iterations; ++it) {
      unchanged = 0;
      current = project_once(current, params_, radius, context.sigma, context.threads, unchanged);
    }
  }
  if (context.summary) {
    if (params_.neighbourhood == "radius") context.summary->set("mls.radius", radius);
    context.summary->set("mls.unchanged_points", static_cast<long long>(unchanged));
  }
  return current;
}

}  // namespace pcsd
