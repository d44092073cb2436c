#include "pcsd/similarity/quadratic_distance.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace pcsd {
namespace {

/// Curvature weight of a tangential direction: α = dκ / (dκ − 1) on the convex side, 0 otherwise
/// (the point-to-plane limit; Mitra et al. clamp negative values to zero).
double alpha(double d, double k) {
  const double dk = d * k;
  return dk < 0.0 ? dk / (dk - 1.0) : 0.0;
}

/// The point's foot on the osculating quadric of sample p (height ½(κ1 a² + κ2 b²) over p's tangent
/// plane), with the quadric's normal and tangents there. Using the sample itself as the foot would
/// overstate the distance of points between samples by ½κt² and make the tangential terms penalise
/// offsets along the surface.
struct Foot {
  Vec3 point, normal, t1, t2;
  double k1, k2;
};
Foot foot_of(const Vec3& x, const Vec3& p, const LocalSurface& s) {
  const Vec3 e = x - p;
  const double a = e.dot(s.d1), b = e.dot(s.d2);
  double k1 = s.k1, k2 = s.k2;
  // Beyond |κ t| ~ 1/2 a quadric says nothing useful about the surface: use the tangent plane there.
  if (std::abs(k1 * a) > 0.5 || std::abs(k2 * b) > 0.5) k1 = k2 = 0.0;
  Foot f;
  f.point = p + a * s.d1 + b * s.d2 + 0.5 * (k1 * a * a + k2 * b * b) * s.normal;
  f.normal = (s.normal - k1 * a * s.d1 - k2 * b * s.d2).normalized();
  f.t1 = (s.d1 + k1 * a * s.normal).normalized();
  f.t2 = f.normal.cross(f.t1);
  f.k1 = k1, f.k2 = k2;
  return f;
}

/// Quadratic squared-distance approximant of y at its foot on the surface near sample p.
double approximant(const Vec3& y, const Vec3& p, const LocalSurface& s) {
  const Foot f = foot_of(y, p, s);
  const Vec3 e = y - f.point;
  const double d = e.dot(f.normal);
  const double a = e.dot(f.t1), b = e.dot(f.t2);
  return d * d + alpha(d, f.k1) * a * a + alpha(d, f.k2) * b * b;
}

}  // namespace

std::unique_ptr<PatchMatcher::CloudModel> QuadraticDistanceMatcher::prepare_cloud(const Points& cloud,
                                                                                 const KdTree& tree, double sigma,
                                                                                 int threads) const {
  return std::make_unique<SurfaceCloud>(cloud, local_surfaces(cloud, tree, params_.curvature_neighbours, threads), sigma);
}

std::unique_ptr<PatchMatcher::Reference> QuadraticDistanceMatcher::prepare(const CloudModel& model,
                                                                          const std::vector<Index>& reference) const {
  return make_surface_patch(static_cast<const SurfaceCloud&>(model), reference);
}

Alignment QuadraticDistanceMatcher::align(const CloudModel& model, const Reference& reference,
                                          const std::vector<Index>& candidate, double give_up_above) const {
  const auto& m = static_cast<const SurfaceCloud&>(model);
  const auto& ref = static_cast<const SurfacePatch&>(reference);
  Alignment result;
  if (candidate.size() < 3 || ref.points.size() < 3) return result;
  Points cand(candidate.size());
  for (std::size_t i = 0; i < candidate.size(); ++i) cand[i] = m.cloud[candidate[i]];
  const Vec3 o = ref.origin;
  // The rotation's unknown in units of the patch's extent, so that A's blocks share a unit and the
  // damping, relative to its trace, is the same whatever the cloud's size.
  const double L = std::max(ref.extent, 1e-300);

  // One Gauss–Newton step on Σ F(T x) (eq. 1 with the quadratic approximant), linearised as
  // y = x + c × (x − o) + t.
  auto step = [&](IcpState& st, bool& small) {
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    double cost = 0.0;
    for (const Vec3& x0 : cand) {
      const Vec3 x = st.T(x0);
      const Index j = ref.tree->nearest(x).index;
      const Foot f = foot_of(x, ref.points[j], ref.surface[j]);
      const double d = (x - f.point).dot(f.normal);
      const std::pair<const Vec3*, double> terms[3] = {
          {&f.normal, 1.0}, {&f.t1, alpha(d, f.k1)}, {&f.t2, alpha(d, f.k2)}};
      for (const auto& [u, w] : terms) {
        if (w <= 0.0) continue;
        const double r = u->dot(x - f.point);
        Eigen::Matrix<double, 6, 1> J;
        J << (x - o).cross(*u) / L, *u;
        A.noalias() += w * J * J.transpose();
        b.noalias() += w * r * J;
        cost += w * r * r;
      }
    }
    cost /= static_cast<double>(cand.size());
    const double mean_diagonal = A.trace() / 6.0;
    A.diagonal().array() += params_.damping * mean_diagonal + 1e-300;
    A.diagonal().head<3>().array() += params_.rotation_damping * mean_diagonal;
    Eigen::Matrix<double, 6, 1> delta = -A.ldlt().solve(b);
    delta.head<3>() /= L;
    small = delta.head<3>().norm() < 1e-9 && delta.tail<3>().norm() < 1e-9 * ref.extent;
    if (delta.allFinite()) {
      const Mat3 dR = rotation_from_vector(delta.head<3>());
      st.T = RigidTransform{dR * st.T.R, dR * (st.T.t - o) + o + delta.tail<3>()};  // y = dR (x − o) + o + dt
    }
    return cost;
  };
  const IcpState best = run_icp(params_, initial_transforms(ref.points, cand, params_.init), give_up_above, step);
  result.transform = best.T;
  result.converged = best.converged;
  result.iterations = best.iterations;
  if (!best.converged) {  // rejected anyway: its last cost is distance enough
    result.distance = std::sqrt(best.cost);
    return result;
  }
  double cost = 0.0;
  for (const Vec3& x0 : cand) {
    const Vec3 x = best.T(x0);
    const Index j = ref.tree->nearest(x).index;
    cost += approximant(x, ref.points[j], ref.surface[j]);
  }
  cost /= static_cast<double>(cand.size());
  if (params_.distance == "symmetric") cost = 0.5 * (cost + reverse_cost(m, ref, candidate, best.T, approximant));
  result.distance = std::sqrt(cost);
  return result;
}

}  // namespace pcsd
