#include "pcsd/baselines/mls.hpp"

#include "pcsd/core/error.hpp"
#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/local_fit.hpp"
#include "pcsd/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace pcsd {
namespace {

/// The robust fit around x over the neighbours within h (of `near`, which may hold more): a Gaussian-weighted
/// plane and height field, then (robust > 0, σ known) refitted with Tukey's biweight of the residuals.
/// `variance`, if given, receives the fitted height's variance above x in units of σ² (fitted_height_variance).
bool robust_fit(const Points& points, const Vec3& x, const std::vector<Neighbor>& near, double h,
                const MlsDenoiser::Params& p, double sigma, LocalQuadric& fit, double* variance) {
  std::vector<Index> idx;
  std::vector<double> w;
  idx.reserve(near.size()), w.reserve(near.size());
  for (const Neighbor& nb : near)
    if (nb.dist2 <= h * h) idx.push_back(nb.index), w.push_back(std::exp(-nb.dist2 / (h * h)));
  if (idx.size() < 3 || !fit_local_quadric(points, idx, w, h, p.order, fit)) return false;
  std::vector<double> fit_weights;  // those of the fit kept, when it is a reweighted one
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
      for (std::size_t j = 0; j < idx.size(); ++j) rw[j] = tukey_biweight(fit.residual(points[idx[j]]) / cut, w[j]);
      LocalQuadric refit;
      if (!fit_local_quadric(points, idx, rw, h, p.order, refit)) break;
      fit = refit;
      fit_weights = rw;
    }
  }
  if (variance) *variance = fitted_height_variance(points, idx, fit_weights.empty() ? w : fit_weights, fit, x);
  return true;
}

/// The MLS projection of x onto the surface fitted around it over `points` (false: no fit, x stays).
bool project_point(const Points& points, const KdTree& tree, const MlsDenoiser::Params& p, double radius, int scales,
                   double sigma, const Vec3& x, Vec3& out) {
  thread_local std::vector<Neighbor> nn;
  if (p.neighbourhood == "knn") tree.knn(x, static_cast<std::size_t>(p.k), nn);
  else tree.radius(x, radius * std::pow(p.scale_growth, scales - 1), nn);
  double h = p.neighbourhood == "knn" && !nn.empty() ? std::sqrt(nn.back().dist2) : radius;
  LocalQuadric fit;
  double variance = 0.0;
  if (nn.size() < 3 || !(h > 0.0) || !robust_fit(points, x, nn, h, p, sigma, fit, scales > 1 ? &variance : nullptr))
    return false;
  if (scales > 1) {
    // LPA-ICI (Katkovnik, Egiazarian, Astola 2002): on the ladder of radii, keep the largest whose
    // confidence interval for the height above x still meets those of all smaller radii. Where the
    // surface is flat the intervals keep meeting and the noise averages over more points (a noisy
    // plane at σ = spacing: the pcsd output follows its pilot there, docs/results.md); at a crease
    // or fine detail a wider fit's bias moves its height out and the ladder stops.
    const Vec3 normal = fit.normal_at(x);
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    auto meets = [&](const LocalQuadric& f, double var) {
      if (!std::isfinite(var)) return false;
      const double z = (f.project(x) - x).dot(normal), half = p.ici * sigma * std::sqrt(var);
      lo = std::max(lo, z - half), hi = std::min(hi, z + half);
      return lo <= hi;
    };
    if (meets(fit, variance)) {
      for (int j = 1; j < scales; ++j) {
        const double hj = radius * std::pow(p.scale_growth, j);
        LocalQuadric wider;
        double var = 0.0;
        if (!robust_fit(points, x, nn, hj, p, sigma, wider, &var) || !meets(wider, var)) break;
        fit = wider, h = hj;
      }
    }
  }
  Vec3 projected = fit.project(x);
  // A height field that shoots off the neighbourhood is not trusted; its plane is.
  if (!projected.allFinite() || (projected - x).norm() > h) {
    fit.quadric = false;
    projected = fit.project(x);
  }
  if (!projected.allFinite()) return false;
  out = projected;
  return true;
}

/// One MLS projection of every point onto the surface fitted around it (`tree` built on `points`);
/// `fitted[i]` says whether point i had a fit (if not, it stays).
Points project_all(const Points& points, const KdTree& tree, const MlsDenoiser::Params& p, double radius, int scales,
                   double sigma, int threads, std::vector<char>& fitted) {
  Points out(points);
  fitted.assign(points.size(), 0);
  parallel_for(
      points.size(), threads,
      [&](std::size_t i) { fitted[i] = project_point(points, tree, p, radius, scales, sigma, points[i], out[i]); }, 64);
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

int MlsDenoiser::ladder(double spacing, double sigma) const {
  // The intervals need σ. Below ladder_min_noise spacings an estimated σ is at the noise estimator's floor
  // on clean coarse models (σ̂ ≈ 0.1–0.2 spacings on bull, cow and elephant; estimate_noise_sigma), i.e.
  // their shape's own misfit, and the wider fits the intervals let through smooth that shape: at 0.1%
  // noise, cow came back at 1.006–1.022× its input's MSE with the ladder, 0.991× without.
  const bool on = sigma > 0.0 && params_.neighbourhood == "radius" && sigma >= params_.ladder_min_noise * spacing;
  return on ? params_.scales : 1;
}

double MlsDenoiser::largest_radius(double spacing, double sigma) const {
  return radius(spacing, sigma) * std::pow(params_.scale_growth, ladder(spacing, sigma) - 1);
}

std::vector<double> MlsDenoiser::displacements(const Points& points, const KdTree& tree, double spacing,
                                               double sigma, int threads) const {
  const double r = radius(spacing, sigma);
  if (!(r > 0.0) || points.empty()) return {};
  std::vector<char> fitted;
  const Points out = project_all(points, tree, params_, r, ladder(spacing, sigma), sigma, threads, fitted);
  // The normal is that of the output's own surface, the plane through the kNormal output points nearest
  // to the projection: steadier than the fit's frame, which tilts with the noise where σ is large against
  // the spacing, and on the sheet the projection landed on (neighbours taken in the input mix a thin
  // structure's two sheets).
  constexpr std::size_t kNormal = 16;
  const KdTree out_tree(out);
  std::vector<double> d(points.size(), -1.0);
  parallel_for(
      points.size(), threads,
      [&](std::size_t i) {
        if (!fitted[i]) return;
        thread_local std::vector<Neighbor> nn;
        out_tree.knn(out[i], kNormal, nn);
        if (nn.size() < 3) return;
        std::vector<Index> idx;
        for (const Neighbor& n : nn) idx.push_back(n.index);
        const double h = std::abs((points[i] - out[i]).dot(principal_frame(out, idx).axes.col(2)));
        if (std::isfinite(h)) d[i] = h;
      },
      64);
  d.erase(std::remove(d.begin(), d.end(), -1.0), d.end());
  return d;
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
  return params_.iterations * largest_radius(context.spacing, context.sigma);
}

Points MlsDenoiser::denoise(const Cloud& noisy, const RunContext& context) const {
  Points current = noisy.points;
  if (current.size() < 3) return current;
  double spacing = context.spacing;
  if ((params_.radius_units != "absolute" || params_.scales > 1) && !(spacing > 0.0)) {
    const KdTree tree(current);
    spacing = median_spacing(current, tree, context.threads);
  }
  if (context.summary && params_.radius_units != "absolute") context.summary->set("mls.spacing", spacing);
  if (params_.scales > 1 && params_.neighbourhood != "radius")
    throw ConfigError("mls: scales > 1 needs neighbourhood: radius (a k-neighbourhood has no ladder of radii)");
  const double radius = this->radius(spacing, context.sigma);
  if (!(radius > 0.0)) return current;  // every point coincides: nothing to fit
  std::size_t unchanged = 0;
  {
    StageTimer timer(context.summary, "mls");
    for (int it = 0; it < params_.iterations; ++it) {
      const KdTree tree(current);
      std::vector<char> fitted;
      current = project_all(current, tree, params_, radius, ladder(spacing, context.sigma), context.sigma,
                            context.threads, fitted);
      unchanged = static_cast<std::size_t>(std::count(fitted.begin(), fitted.end(), 0));
    }
  }
  if (context.summary) {
    if (params_.neighbourhood == "radius") context.summary->set("mls.radius", radius);
    if (params_.scales > 1) context.summary->set("mls.scales_used", static_cast<long long>(ladder(spacing, context.sigma)));
    context.summary->set("mls.unchanged_points", static_cast<long long>(unchanged));
  }
  return current;
}

}  // namespace pcsd
