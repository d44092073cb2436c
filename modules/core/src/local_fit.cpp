#include "pcsd/core/local_fit.hpp"

#include "pcsd/core/parallel.hpp"
#include "pcsd/core/random.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace pcsd {

Vec3 LocalQuadric::project(const Vec3& x) const {
  const Vec3 d = (x - frame.centroid) / scale;
  const double u = d.dot(frame.axes.col(0)), v = d.dot(frame.axes.col(1));
  const double w = quadric ? c(0) + c(1) * u + c(2) * v + c(3) * u * u + c(4) * u * v + c(5) * v * v : 0.0;
  return frame.centroid + scale * (u * frame.axes.col(0) + v * frame.axes.col(1) + w * frame.axes.col(2));
}

double LocalQuadric::residual(const Vec3& x) const { return (x - project(x)).dot(frame.axes.col(2)); }

Vec3 LocalQuadric::normal_at(const Vec3& x) const {
  if (!quadric) return frame.axes.col(2);
  const Vec3 d = (x - frame.centroid) / scale;
  const double u = d.dot(frame.axes.col(0)), v = d.dot(frame.axes.col(1));
  const double wu = c(1) + 2 * c(3) * u + c(4) * v, wv = c(2) + c(4) * u + 2 * c(5) * v;
  return (frame.axes.col(2) - wu * frame.axes.col(0) - wv * frame.axes.col(1)).normalized();
}

void LocalQuadric::curvature(double& k1, double& k2, Vec3& d1, Vec3& d2) const {
  k1 = k2 = 0.0;
  d1 = frame.axes.col(0), d2 = frame.axes.col(1);
  if (!quadric) return;
  // Shape operator of the height field at the origin: (I + ∇w∇wᵀ)^{-1/2} H (I + ∇w∇wᵀ)^{-1/2} / √(1+|∇w|²);
  // for the small slopes of a fit over its own PCA plane, H/(1+|∇w|²)^{3/2} is accurate enough.
  Eigen::Matrix2d H;
  H << 2 * c(3), c(4), c(4), 2 * c(5);
  const double g2 = c(1) * c(1) + c(2) * c(2);
  H /= std::pow(1.0 + g2, 1.5) * scale;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(H);
  k1 = eig.eigenvalues()(1), k2 = eig.eigenvalues()(0);
  const Eigen::Vector2d a = eig.eigenvectors().col(1), b = eig.eigenvectors().col(0);
  d1 = a(0) * frame.axes.col(0) + a(1) * frame.axes.col(1);
  d2 = b(0) * frame.axes.col(0) + b(1) * frame.axes.col(1);
}

namespace {
/// q's offset from the frame's centroid over `scale`: its height field coordinates' common part.
Vec3 scaled_offset(const Frame& frame, double scale, const Vec3& q) { return (q - frame.centroid) / scale; }

/// The height field's design row (1, u, v, u², uv, v²) of a scaled offset d, in the frame's tangent coordinates.
Eigen::Matrix<double, 6, 1> design_row(const Frame& frame, const Vec3& d) {
  const double u = d.dot(frame.axes.col(0)), v = d.dot(frame.axes.col(1));
  Eigen::Matrix<double, 6, 1> row;
  row << 1.0, u, v, u * u, u * v, v * v;
  return row;
}
}  // namespace

bool fit_local_quadric(const Points& points, const std::vector<Index>& indices, const std::vector<double>& weights,
                       double scale, int order, LocalQuadric& out) {
  out = LocalQuadric{};
  if (indices.size() < 3 || !(scale > 0.0)) return false;
  out.frame = principal_frame(points, indices, weights);
  out.scale = scale;
  if (!out.frame.centroid.allFinite() || !out.frame.axes.allFinite()) return false;
  if (order < 2 || indices.size() < 6) return true;
  const Vec3 n = out.frame.axes.col(2);
  Eigen::Matrix<double, 6, 6> AtA = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> Atb = Eigen::Matrix<double, 6, 1>::Zero();
  for (std::size_t j = 0; j < indices.size(); ++j) {
    const double w = weights.empty() ? 1.0 : weights[j];
    const Vec3 d = scaled_offset(out.frame, scale, points[indices[j]]);
    const Eigen::Matrix<double, 6, 1> row = design_row(out.frame, d);
    AtA.noalias() += w * row * row.transpose();
    Atb.noalias() += w * d.dot(n) * row;
  }
  // Rank-revealing solve: points on a line (or too clustered) leave the quadric undetermined.
  const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 6, 6>> qr(AtA);
  if (qr.rank() < 6 || qr.maxPivot() <= 0.0) return true;
  const Eigen::Matrix<double, 6, 1> c = qr.solve(Atb);
  // Normal equations square the condition number; reject fits whose coefficients are not sane.
  if (!c.allFinite() || c.cwiseAbs().maxCoeff() > 1e6) return true;
  out.c = c;
  out.quadric = true;
  return true;
}

double fitted_height_variance(const Points& points, const std::vector<Index>& indices, const std::vector<double>& weights,
                              const LocalQuadric& fit, const Vec3& x) {
  // A plane-only fit (weighted PCA) is, for the small slopes of noise, the least-squares plane 1, u, v.
  const int m = fit.quadric ? 6 : 3;
  Eigen::Matrix<double, 6, 6> A1 = Eigen::Matrix<double, 6, 6>::Zero(), A2 = Eigen::Matrix<double, 6, 6>::Zero();
  for (std::size_t j = 0; j < indices.size(); ++j) {
    const double w = weights.empty() ? 1.0 : weights[j];
    const Eigen::Matrix<double, 6, 1> row = design_row(fit.frame, scaled_offset(fit.frame, fit.scale, points[indices[j]]));
    A1.noalias() += w * row * row.transpose();
    A2.noalias() += w * w * row * row.transpose();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A1.topLeftCorner(m, m));
  if (qr.rank() < m) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd t = qr.solve(Eigen::VectorXd(design_row(fit.frame, scaled_offset(fit.frame, fit.scale, x)).head(m)));
  return t.dot(A2.topLeftCorner(m, m) * t);
}

bool fit_knn_quadric(const Points& points, const KdTree& tree, const Vec3& x, std::size_t k, std::vector<Neighbor>& nn,
                     LocalQuadric& out) {
  tree.knn(x, k, nn);
  if (nn.size() < 3) return false;
  const double h = std::sqrt(nn.back().dist2);
  if (!(h > 0.0)) return false;
  std::vector<Index> idx(nn.size());
  std::vector<double> w(nn.size());
  for (std::size_t j = 0; j < nn.size(); ++j) idx[j] = nn[j].index, w[j] = std::exp(-nn[j].dist2 / (h * h));
  return fit_local_quadric(points, idx, w, h, 2, out);
}

Vec3 project_knn_quadric(const Points& points, const KdTree& tree, const Vec3& x, std::size_t k) {
  std::vector<Neighbor> nn, foot;
  LocalQuadric q;
  const bool fitted = fit_knn_quadric(points, tree, x, k, nn, q);  // fills nn whenever points is not empty
  const Vec3& nearest = points[nn[0].index];
  if (!fitted) return nearest;
  const Vec3 y = q.project(x);
  if (!y.allFinite()) return nearest;
  // A foot outside the fit's support (farther from every point than the fitted points lie from the
  // nearest one) is the quadric's extrapolation, not the surface: on man at 1% (pipeline.thin's
  // projection) such feet lay 10–15σ from points whose input was within σ of the mesh.
  double support2 = 0.0;
  for (const Neighbor& n : nn) support2 = std::max(support2, (points[n.index] - nearest).squaredNorm());
  tree.knn(y, 1, foot);
  return foot[0].dist2 > support2 ? nearest : y;
}

std::size_t project_outliers(Points& points, double sigma, double threshold, std::size_t k, int threads) {
  if (!(threshold > 0.0) || !(sigma > 0.0) || k < 6 || points.size() <= k) return 0;
  // Each point's surface: a quadric over its k nearest others (a stray point would hold a fit that
  // counted itself), Tukey-reweighted so that a stray point among them does not bend it. It is sound if
  // three quarters of them lie within kSound × σ of it: on smooth ground a denoised output's points lie
  // within a fraction of σ of their quadric; a crease, a corner, or a scatter of stray points fits worse.
  constexpr double kSound = 2.0, kCut = 4.0, kSteep = 0.5;
  constexpr int kReweightings = 3;
  const Points in = points;
  const KdTree tree(in);
  std::vector<LocalQuadric> fit(in.size());
  std::vector<double> support(in.size(), 0.0);
  std::vector<char> sound(in.size(), 0);
  // Each point's k + 1 nearest (itself among them), nearest first, found once for the three passes.
  const std::size_t row = k + 1;
  std::vector<Neighbor> near(in.size() * row);
  std::vector<std::size_t> found(in.size(), 0);
  auto neighbours = [&](std::size_t j) { return near.begin() + static_cast<std::ptrdiff_t>(j * row); };
  parallel_for(
      in.size(), threads,
      [&](std::size_t j) {
        std::vector<Neighbor> nn;
        tree.knn(in[j], row, nn);
        found[j] = nn.size();
        std::copy(nn.begin(), nn.end(), neighbours(j));
        const double h2 = nn.back().dist2;
        if (!(h2 > 0.0)) return;
        std::vector<Index> idx;
        std::vector<double> w;
        for (const Neighbor& n : nn)
          if (n.index != j && idx.size() < k) idx.push_back(n.index), w.push_back(std::exp(-n.dist2 / h2));
        std::vector<double> rw(idx.size()), r(idx.size());
        LocalQuadric q;
        if (!fit_local_quadric(in, idx, w, std::sqrt(h2), 2, q)) return;
        for (int it = 0; it < kReweightings; ++it) {
          for (std::size_t m = 0; m < idx.size(); ++m)
            rw[m] = tukey_biweight(q.residual(in[idx[m]]) / (kCut * sigma), w[m]);
          LocalQuadric refit;
          if (!fit_local_quadric(in, idx, rw, std::sqrt(h2), 2, refit)) break;
          q = refit;
        }
        for (std::size_t m = 0; m < idx.size(); ++m) r[m] = std::abs(q.residual(in[idx[m]]));
        fit[j] = q;
        support[j] = std::sqrt(h2);
        // Three quarters, not a median: a quadric passes through 6 of any 16 points, and near 8 of a
        // sparse scatter of stray points, which a median would call sound.
        const auto q3 = r.begin() + static_cast<std::ptrdiff_t>((3 * r.size() + 3) / 4 - 1);
        std::nth_element(r.begin(), q3, r.end());
        sound[j] = *q3 <= kSound * sigma;
      },
      64);
  // A fit whose support is over twice the median of its neighbours' is a stray point's, reaching out to
  // the surface: on fandisk's flat faces such fits pass within 2σ of most of their neighbours, and near
  // the other stray points in the plane's extension.
  std::vector<char> compact(in.size(), 0);
  parallel_for(
      in.size(), threads,
      [&](std::size_t j) {
        if (!sound[j]) return;
        std::vector<double> around;
        for (auto n = neighbours(j); n != neighbours(j) + static_cast<std::ptrdiff_t>(found[j]); ++n)
          if (n->index != j) around.push_back(support[n->index]);
        compact[j] = support[j] <= 2.0 * median(std::move(around));
      },
      256);
  for (std::size_t j = 0; j < in.size(); ++j) sound[j] = sound[j] && compact[j];
  // A point stays if a sound fit among its k nearest (its own included) passes within threshold × σ of
  // it, or it lies within the support of another point's sound fit, or it sits less steeply than 30°
  // above a fit from that fit's point (off by under half their distance). Near a corner, fits sound over
  // three quarters of their points bend towards the other faces and miss points there by 8-10σ (a cube
  // at σ = 0.002), but those points lie within their support. Beyond a rim or across a gap in the
  // sampling, a point lies along a fit, not above it. A point that no fit holds, with a sound one among
  // its neighbours, moves onto the nearest one (where the foot would leave that fit's support, onto the
  // fit's foot of its own point). Sparse corners of coarse models look the same: at 0.1% noise cheese's
  // lone corner vertices, 9 nearest-point distances from the rest, move (docs/results.md), which is
  // why pipeline.outliers is off unless asked for.
  std::vector<char> moved(in.size(), 0);
  parallel_for(
      in.size(), threads,
      [&](std::size_t i) {
        Index target = static_cast<Index>(in.size());
        for (auto n = neighbours(i); n != neighbours(i) + static_cast<std::ptrdiff_t>(std::min(found[i], k)); ++n) {
          const Index j = n->index;
          if (!sound[j]) continue;
          const bool within = j != i && n->dist2 <= support[j] * support[j];
          if (within || std::abs(fit[j].residual(in[i])) <= std::max(threshold * sigma, kSteep * std::sqrt(n->dist2))) return;
          if (target == in.size() && j != i) target = j;
        }
        if (target == in.size()) return;
        const Vec3 y = fit[target].project(in[i]);
        const bool inside = y.allFinite() && (y - in[target]).norm() <= support[target];
        points[i] = inside ? y : fit[target].project(in[target]);
        moved[i] = 1;
      },
      256);
  return static_cast<std::size_t>(std::count(moved.begin(), moved.end(), 1));
}

std::vector<LocalSurface> local_surfaces(const Points& points, const KdTree& tree, int k, int threads) {
  std::vector<LocalSurface> out(points.size());
  parallel_for(
      points.size(), threads,
      [&](std::size_t i) {
        std::vector<Neighbor> nn;
        LocalQuadric q;
        if (!fit_knn_quadric(points, tree, points[i], static_cast<std::size_t>(k), nn, q)) return;
        LocalSurface& s = out[i];
        s.normal = q.normal_at(points[i]);
        q.curvature(s.k1, s.k2, s.d1, s.d2);
        // Keep the frame orthonormal around the (possibly tilted) normal.
        s.d1 = (s.d1 - s.d1.dot(s.normal) * s.normal).normalized();
        s.d2 = s.normal.cross(s.d1);
        if (!s.normal.allFinite() || !s.d1.allFinite() || !std::isfinite(s.k1) || !std::isfinite(s.k2)) s = LocalSurface{};
      },
      64);
  return out;
}

namespace {

/// |leave-one-out residual| of x against a robust (Tukey IRLS) quadric fitted to `idx`, divided by
/// √(1 + leverage of x), so that its scale is the noise σ when the model holds.
bool loo_residual(const Points& p, const std::vector<Index>& idx, const Vec3& x, double h, double& out) {
  const Frame f = principal_frame(p, idx);
  using Row = Eigen::Matrix<double, 6, 1>;
  auto regressors = [&](const Vec3& y, double& height) {
    const Vec3 d = scaled_offset(f, h, y);
    height = d.dot(f.axes.col(2));
    return design_row(f, d);
  };
  std::vector<Row> rows(idx.size());
  std::vector<double> heights(idx.size()), wt(idx.size(), 1.0), res(idx.size());
  for (std::size_t j = 0; j < idx.size(); ++j) rows[j] = regressors(p[idx[j]], heights[j]);
  Row c;
  Eigen::Matrix<double, 6, 6> A;
  constexpr int kReweightings = 3;
  for (int it = 0;; ++it) {
    A.setZero();
    Row b = Row::Zero();
    for (std::size_t j = 0; j < rows.size(); ++j) {
      A.noalias() += wt[j] * rows[j] * rows[j].transpose();
      b.noalias() += wt[j] * heights[j] * rows[j];
    }
    const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 6, 6>> qr(A);
    if (qr.rank() < 6) return false;
    c = qr.solve(b);
    if (it == kReweightings) break;
    for (std::size_t j = 0; j < rows.size(); ++j) res[j] = std::abs(heights[j] - rows[j].dot(c));
    const double s = 1.4826 * median(res);
    if (!(s > 0.0)) break;
    for (std::size_t j = 0; j < rows.size(); ++j) {
      const double u = res[j] / (4.685 * s);  // Tukey's biweight, 95% efficiency constant
      wt[j] = tukey_biweight(u);
    }
  }
  // Var(prediction) = σ² r₀ᵀ A⁻¹ (Σ w² r rᵀ) A⁻¹ r₀ for weighted least squares.
  Eigen::Matrix<double, 6, 6> B = Eigen::Matrix<double, 6, 6>::Zero();
  for (std::size_t j = 0; j < rows.size(); ++j) B.noalias() += wt[j] * wt[j] * rows[j] * rows[j].transpose();
  double h0 = 0.0;
  const Row r0 = regressors(x, h0);
  const Row a = A.ldlt().solve(r0);
  out = std::abs(h0 - r0.dot(c)) * h / std::sqrt(1.0 + a.dot(B * a));
  return std::isfinite(out);
}

/// Leave-out residuals of one rung of the noise estimate's ladder, at their samples' positions.
struct RungResiduals {
  Points where;
  std::vector<double> residual;
};

/// The noise is the same everywhere on the cloud; a shape's departure from a quadric is not (on a
/// coarsely meshed curved model it grows with the curvature). So σ is at most the residual scale of
/// the cloud's quietest parts: the 10th percentile, over the samples, of 1.4826 × the median |residual|
/// of their kLocal nearest samples, × kMargin. For pure noise that percentile reads 0.74σ (the median
/// of 32 |residuals| has a relative sd of 0.21), so the bound is 1.1σ there and does not bind.
double quiet_scale(const RungResiduals& rung, int threads) {
  constexpr std::size_t kLocal = 32;
  constexpr double kMargin = 1.5;
  const std::size_t n = rung.residual.size();
  if (n < 10 * kLocal) return std::numeric_limits<double>::infinity();
  const KdTree tree(rung.where);
  std::vector<double> local(n);
  parallel_for(
      n, threads,
      [&](std::size_t s) {
        std::vector<Neighbor> nn;
        tree.knn(rung.where[s], kLocal, nn);
        std::vector<double> r(nn.size());
        for (std::size_t k = 0; k < nn.size(); ++k) r[k] = rung.residual[nn[k].index];
        local[s] = 1.4826 * median(std::move(r));
      },
      64);
  std::nth_element(local.begin(), local.begin() + static_cast<std::ptrdiff_t>(n / 10), local.end());
  return kMargin * local[n / 10];
}

}  // namespace

double estimate_noise_sigma(const Points& points, const KdTree& tree, int threads, std::size_t max_samples,
                            double spacing, bool quiet_bound) {
  if (points.size() < 16) return 0.0;
  if (!(spacing > 0.0)) spacing = median_spacing(points, tree, threads);
  if (!(spacing > 0.0)) return 0.0;
  const std::size_t stride = std::max<std::size_t>(1, (points.size() + max_samples - 1) / max_samples);
  constexpr std::size_t kFitPoints = 40;      // points per local fit (the neighbourhood is thinned to this)
  // Twice the quadric's six unknowns. Larger minimum neighbourhoods read the shape's own departure from
  // a quadric as noise on coarsely sampled curved models: on clean bull/cow/elephant, 24 points gave
  // σ̂ ≈ 0.2–0.4 spacings, 12 points half that (0.1% noise: +166–337% → +76–123%); CAD models (fandisk,
  // blade, mech-holes-shark) stay within ±9% at 0.5–2% noise.
  constexpr std::size_t kMinPoints = 12;
  constexpr double kWidthPerSigma = 3.0;      // a fit over radius ≥ 3σ no longer follows the noise
  constexpr double kGrowth = 1.4;

  // Residual scale of fits over radius R, on a random thinning of the cloud that leaves ≈ kFitPoints
  // points within R (so wide neighbourhoods stay cheap). The ball is re-centred on the sample's projection
  // onto its neighbourhood's plane: a ball around the noisy point itself keeps, at its rim, only points at
  // the sample's own height, which bends the fitted surface away from the sample at the centre and
  // inflates the estimate (+10% on a plane at σ ≈ spacing). `count` is the median number of points of
  // the (unthinned) cloud within R of a point.
  auto residual_scale = [&](double R, double& count, RungResiduals& rung) {
    rung.where.clear();
    rung.residual.clear();
    std::vector<double> counts;
    std::vector<Neighbor> nn;
    for (std::size_t i = 0; i < points.size(); i += 1 + points.size() / 200) {
      tree.radius(points[i], R, nn);
      counts.push_back(static_cast<double>(nn.size()));
    }
    count = median(counts);
    const double keep = std::min(1.0, static_cast<double>(kFitPoints) / std::max(1.0, count));
    // keep = 1 draws every point (uniform() < 1): the cloud and its tree serve as they are, instead of
    // a copy of both (at 10⁷ points the copy was 240 MB of the estimate's 510 MB).
    Points thinned;
    std::vector<Index> original;
    std::unique_ptr<KdTree> thinned_tree;
    if (keep < 1.0) {
      Rng rng(0x5157A);
      for (std::size_t i = 0; i < points.size(); ++i)
        if (rng.uniform() < keep) thinned.push_back(points[i]), original.push_back(static_cast<Index>(i));
      if (thinned.size() < kMinPoints + 1) return 0.0;
      thinned_tree = std::make_unique<KdTree>(thinned);
    }
    const Points& thin = thinned_tree ? thinned : points;
    const KdTree& thin_tree = thinned_tree ? *thinned_tree : tree;
    if (thin.size() < kMinPoints + 1) return 0.0;
    const std::size_t samples = (points.size() + stride - 1) / stride;
    std::vector<double> r(samples, -1.0);
    parallel_for(
        samples, threads,
        [&](std::size_t s) {
          const std::size_t i = s * stride;
          const Vec3& x = points[i];
          std::vector<Neighbor> near;
          std::vector<Index> idx;
          auto gather = [&](const Vec3& centre) {
            thin_tree.radius(centre, R, near);
            if (near.size() < kMinPoints + 1) thin_tree.knn(centre, kMinPoints + 1, near);
            idx.clear();
            for (const Neighbor& n : near)
              if ((thinned_tree ? original[n.index] : n.index) != i) idx.push_back(n.index);
          };
          gather(x);
          if (idx.size() < 8) return;
          const Frame f = principal_frame(thin, idx);
          gather(x - (x - f.centroid).dot(f.axes.col(2)) * f.axes.col(2));
          if (idx.size() < 8) return;
          double res = 0.0;
          if (loo_residual(thin, idx, x, std::sqrt(near.back().dist2), res)) r[s] = res;
        },
        64);
    for (std::size_t s = 0; s < samples; ++s)
      if (r[s] >= 0.0) rung.where.push_back(points[s * stride]), rung.residual.push_back(r[s]);
    return 1.4826 * median(rung.residual);
  };
  // The smallest radius on a geometric ladder that is wide compared with the σ it measures: smaller
  // ones follow the noise (underestimate), larger ones add shape misfit (overestimate). Between the
  // last narrow rung and the first wide one, σ is read where R = kWidthPerSigma·σ(R) (log-linear in
  // R): stopping on whole rungs made the estimate jump by a rung's misfit when the width test was
  // marginal (fandisk σ = 0.02: +5% or +22% by noise seed).
  double R = 1.5 * spacing;  // ≈ the 12 nearest points: the ladder starts at kMinPoints
  double count = 0.0;
  RungResiduals rung, next_rung;
  double sigma = residual_scale(R, count, rung);
  double narrow_R = 0.0, narrow_sigma = 0.0;  // the last rung that was not wide
  auto at_width = [&]() {
    if (!(narrow_R > 0.0) || !(narrow_sigma > 0.0) || !(sigma > 0.0)) return sigma;
    // g(t) = log R − log(kWidthPerSigma σ) at t = log R: negative on the narrow rung, ≥ 0 on the wide one.
    const double g0 = std::log(narrow_R / (kWidthPerSigma * narrow_sigma));
    const double g1 = std::log(R / (kWidthPerSigma * sigma));
    const double u = g1 - g0 > 0.0 ? std::clamp(-g0 / (g1 - g0), 0.0, 1.0) : 1.0;
    return narrow_sigma * std::pow(sigma / narrow_sigma, u);
  };
  // Below 0.2 spacings (nearly clean inputs) the reading is where a coarse curved model's misfit
  // shows, so it is bounded by the scale of the cloud's quietest parts (quiet_scale). At 0.1% of the
  // size that gave elk, dino and cow σ̂ = 2.2 / 1.9 / 2.1σ instead of 2.8 / 2.1 / 2.2σ (noise seed 1),
  // and outputs below their input's MSE instead of above it. Dense CAD models lose some: their flat
  // faces took the higher reading's extra smoothing for free (anchor_dense: 0.31× → 0.51× its input's
  // MSE). At higher noise the residual scale varies for other reasons (thin parts, truncated balls):
  // without the gate the bound read man at 4% as 0.55σ.
  auto result = [&](double value) {
    return quiet_bound && value < 0.2 * spacing ? std::min(value, quiet_scale(rung, threads)) : value;
  };
  for (int step = 1; step < 16; ++step) {
    const bool wide = R >= kWidthPerSigma * sigma;
    if (wide && sigma < 0.2 * R) return result(at_width());
    // Where σ is comparable to R (densely sampled noisy clouds) the ball truncates the noise, and the
    // truncated scale grows with R while still passing the width test. A true noise scale stays put
    // on the next rung. A ball that lies inside the noise's slab, rather than across a surface, holds
    // a number of points that grows with its volume (×1.4³ = 2.7 per rung), not its area (×1.96):
    // above ×1.4^2.5 = 2.3 such a rung is never the noise scale. Below kMinPoints points the ratio is
    // too noisy to use (cow's vertices at 0.5%, one seed: +9%). Without this test, truncated scales
    // passed (σ̂ = 0.07–0.25σ): blade, bunny and armadillo's vertices at 4%, 10⁵ samples of blade at
    // 0.5–4% and of elephant and cow at 2%; the run then barely denoised (blade's vertices at 4%: MSE
    // 0.88× the input's, 0.55× with the true σ).
    // Where the count can be read (≥ kMinPoints points) and grows like an area, the ball spans the
    // noise, and a larger scale on the next rung is the shape's departure from a quadric, not
    // truncation: the rung is the noise scale whatever the next one reads. Climbing on from it read
    // misfit: vertices at 2% of the size gave σ̂ = 15σ on cheese, 3.0σ on femur, 2.2σ on homer, and
    // the run returned cheese at 2.8× its input's MSE.
    // Inside the slab the truncated scale grows with the ball as well (×1.4 per rung), where a surface's
    // stays put, so the rung is inside the noise only when count and scale together grow past the
    // midpoint of a surface's (×1.4², ×1) and the slab's (×1.4³, ×1.4): a product above ×1.4³. A thin
    // tube bends into the ball and its count grows faster than an area: knot1's vertices at 2% of the
    // size (tube radius ≈ 4σ) read ×2.36 in count and ×1.13 in scale on the first wide rung, and the
    // count test alone climbed into the tube's cross-section: σ̂ = 3.95σ, and the run returned the
    // cloud at 1.6× its input's MSE (0.23× with this test).
    double next_count = 0.0;
    const double next = residual_scale(R * kGrowth, next_count, next_rung);
    const bool inside_noise = count >= kMinPoints && next_count > std::pow(kGrowth, 2.5) * count &&
                              next_count * next > std::pow(kGrowth, 3.0) * count * sigma;
    if (wide && !inside_noise && (next < 1.3 * sigma || count >= kMinPoints)) return result(at_width());
    if (!wide) narrow_R = R, narrow_sigma = sigma;
    R *= kGrowth;
    sigma = next;
    count = next_count;
    std::swap(rung, next_rung);
  }
  return sigma;
}

}  // namespace pcsd
