#pragma once
/// Local surface fits shared by MLS, the noise estimator and curvature-aware matching: a weighted PCA
/// plane and a weighted quadratic height field over it (Levin's MLS fit).
#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/types.hpp"

#include <cmath>
#include <vector>

namespace pcsd {

/// w(u, v) = c0 + c1 u + c2 v + c3 u² + c4 uv + c5 v² over the plane (centroid, e1, e2), with u, v, w
/// in units of `scale`.
struct LocalQuadric {
  Frame frame;                 ///< centroid and axes; axes.col(2) is the plane normal
  double scale = 1.0;          ///< length unit of the fit (conditioning)
  Eigen::Matrix<double, 6, 1> c = Eigen::Matrix<double, 6, 1>::Zero();
  bool quadric = false;        ///< false: only the plane could be fitted

  /// The point of the fitted surface above x's tangent coordinates.
  Vec3 project(const Vec3& x) const;
  /// Signed offset of x from the fitted surface along the plane normal.
  double residual(const Vec3& x) const;
  /// Normal of the fitted surface at x's tangent coordinates (unit, on the side of axes.col(2)).
  Vec3 normal_at(const Vec3& x) const;
  /// Principal curvatures (1 / length, signed with respect to axes.col(2)) and directions at the centroid.
  void curvature(double& k1, double& k2, Vec3& d1, Vec3& d2) const;
};

/// A prior weight w times Tukey's biweight (1 − u²)² for |u| < 1, else 0 (u = residual / cut-off): the
/// weight of robust refits.
inline double tukey_biweight(double u, double w = 1.0) {
  return std::abs(u) < 1.0 ? w * (1.0 - u * u) * (1.0 - u * u) : 0.0;
}

/// Fits the plane, then (order 2 and ≥ 6 points in general position) the height field. `weights` may be
/// empty (all 1). Returns false when not even a plane can be fitted (fewer than 3 points or zero weight).
bool fit_local_quadric(const Points& points, const std::vector<Index>& indices, const std::vector<double>& weights,
                       double scale, int order, LocalQuadric& out);

/// The variance, in units of the noise variance, of the height that `fit` (made by fit_local_quadric over
/// `indices` with `weights`) gives above x, for i.i.d. noise on the heights: lᵀ(AᵀWA)⁻¹AᵀW²A(AᵀWA)⁻¹l, A the
/// design matrix (1, u, v and, for a quadric, u², uv, v²) and l its row at x (uniform weights, at the
/// centroid: 1/n). The plane's position is taken as exact. NaN when the normal equations are singular.
double fitted_height_variance(const Points& points, const std::vector<Index>& indices, const std::vector<double>& weights,
                              const LocalQuadric& fit, const Vec3& x);

/// The order-2 fit over the k points of `points` nearest to x, Gaussian-weighted at the k-th distance
/// (scale). `nn` receives those neighbours. False when they do not determine even a plane.
bool fit_knn_quadric(const Points& points, const KdTree& tree, const Vec3& x, std::size_t k, std::vector<Neighbor>& nn,
                     LocalQuadric& out);

/// x projected onto the order-2 fit over its k nearest points of `points` (fit_knn_quadric). Where the fit
/// fails, or its foot lies farther from every point than the fitted points lie from the nearest of them
/// (the quadric extrapolated), the nearest point instead. `points` must not be empty.
Vec3 project_knn_quadric(const Points& points, const KdTree& tree, const Vec3& x, std::size_t k);

/// Stray points moved onto the surface. Each point gets a robust (Tukey-reweighted) quadric over its k
/// nearest others. The fit is sound where three quarters of those lie within 2σ of it and its support
/// (the k-th distance) is at most twice the median of its neighbours'. A point stays if it lies within
/// `threshold` × σ of a sound fit among its k nearest (its own included), within the support of another
/// point's sound fit, or less steeply than 30° above one, seen from its point.
/// A point that no sound fit holds, with a sound one among its neighbours, moves onto the nearest such
/// fit. Every test reads the positions as given, so the result depends on neither the order nor the
/// thread count. Returns how many points moved; none if threshold or σ is ≤ 0.
std::size_t project_outliers(Points& points, double sigma, double threshold, std::size_t k, int threads);

/// Per-point local surface of a cloud: unit normal, principal directions and curvatures, from a
/// quadric fit over the k nearest neighbours. Normals are oriented consistently only locally.
struct LocalSurface {
  Vec3 normal = Vec3::UnitZ();
  Vec3 d1 = Vec3::UnitX(), d2 = Vec3::UnitY();
  double k1 = 0.0, k2 = 0.0;
};
std::vector<LocalSurface> local_surfaces(const Points& points, const KdTree& tree, int k, int threads);

/// Robust estimate of the std of i.i.d. Gaussian noise on each coordinate: 1.4826 × the median absolute
/// leave-one-out residual of local quadric fits, with neighbourhoods grown until they are wide compared
/// with the noise (so the fitted surface cannot follow it). With `quiet_bound`, below 0.2 spacings it is
/// at most 1.5× the residual scale of the cloud's quietest parts (i.i.d. noise is the same everywhere, a
/// coarse model's misfit is not). Deterministic; uses ≤ `max_samples` points.
/// `spacing` is the cloud's median_spacing if the caller has it (0 = measure it here).
constexpr std::size_t kNoiseSamples = 20000;
double estimate_noise_sigma(const Points& points, const KdTree& tree, int threads, std::size_t max_samples = kNoiseSamples,
                            double spacing = 0.0, bool quiet_bound = true);

}  // namespace pcsd
