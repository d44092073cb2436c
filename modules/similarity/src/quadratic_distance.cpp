#include "pcsd/similarity/quadratic_distance.hpp"

#include "pcsd/core/local_fit.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace pcsd {
namespace {

struct Model : PatchMatcher::CloudModel {
  const Points& cloud;
  std::vector<LocalSurface> surface;
  Model(const Points& c, std::vector<LocalSurface> s) : cloud(c), surface(std::move(s)) {}
};

struct Ref : PatchMatcher::Reference {
  Points points;
  std::vector<LocalSurface> surface;
  Vec3 origin = Vec3::Zero();  // linearisation centre: rotations about it are well conditioned
  std::unique_ptr<KdTree> tree;
};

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
  double a = e.dot(s.d1), b = e.dot(s.d2);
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

struct State {
  RigidTransform T;
  double cost = std::numeric_limits<double>::infinity();
  bool converged = false;
  int iterations = 0;
};

}  // namespace

std::unique_ptr<PatchMatcher::CloudModel> QuadraticDistanceMatcher::prepare_cloud(const Points& cloud,
                                                                                 const KdTree& tree, double,
                                                                                 int threads) const {
  return std::make_unique<Model>(cloud, local_surfaces(cloud, tree, params_.curvature_neighbours, threads));
}

std::unique_ptr<PatchMatcher::Reference> QuadraticDistanceMatcher::prepare(const CloudModel& model,
                                                                          const std::vector<Index>& reference) const {
  const auto& m = static_cast<const Model&>(model);
  auto ref = std::make_unique<Ref>();
  ref->points.reserve(reference.size());
  for (const Index i : reference) {
    ref->points.push_back(m.cloud[i]);
    ref->surface.push_back(m.surface[i]);
    ref->origin += m.cloud[i];
  }
  if (!reference.empty()) ref->origin /= static_cast<double>(reference.size());
  ref->tree = std::make_unique<KdTree>(ref->points);
  return ref;
}

Alignment QuadraticDistanceMatcher::align(const CloudModel& model, const Reference& reference,
                                          const std::vector<Index>& candidate, double give_up_above) const {
  const auto& m = static_cast<const Model&>(model);
  const auto& ref = static_cast<const Ref&>(reference);
  Alignment result;
  if (candidate.size() < 3 || ref.points.size() < 3) return result;
  Points cand(candidate.size());
  for (std::size_t i = 0; i < candidate.size(); ++i) cand[i] = m.cloud[candidate[i]];
  const Vec3 o = ref.origin;
  std::vector<Neighbor> nn;

  // Steps this small (radians, and model units relative to the reference's extent) mean convergence.
  double extent = 0.0;
  for (const Vec3& p : ref.points) extent = std::max(extent, (p - o).norm());
  const double tiny_step = 1e-9;

  // One Gauss–Newton step on Σ F(T x) (eq. 1 with the quadratic approximant); returns the cost before it
  // and sets `small` when the step was negligible.
  auto step = [&](State& st, bool& small) {
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    double cost = 0.0;
    for (const Vec3& x0 : cand) {
      const Vec3 x = st.T(x0);
      ref.tree->knn(x, 1, nn);
      const Foot f = foot_of(x, ref.points[nn[0].index], ref.surface[nn[0].index]);
      const double d = (x - f.point).dot(f.normal);
      const std::pair<const Vec3*, double> terms[3] = {
          {&f.normal, 1.0}, {&f.t1, alpha(d, f.k1)}, {&f.t2, alpha(d, f.k2)}};
      for (const auto& [u, w] : terms) {
        if (w <= 0.0) continue;
        const double r = u->dot(x - f.point);
        Eigen::Matrix<double, 6, 1> J;
        J << (x - o).cross(*u), *u;
        A.noalias() += w * J * J.transpose();
        b.noalias() += w * r * J;
        cost += w * r * r;
      }
    }
    cost /= static_cast<double>(cand.size());
    const double lambda = params_.damping * A.trace() / 6.0 + 1e-300;
    A.diagonal().array() += lambda;
    const Eigen::Matrix<double, 6, 1> delta = -A.ldlt().solve(b);
    small = delta.head<3>().norm() < tiny_step && delta.tail<3>().norm() < tiny_step * extent;
    if (delta.allFinite()) {
      const Mat3 dR = rotation_from_vector(delta.head<3>());
      // y = dR (x − o) + o + dt, composed with the current transform.
      st.T = RigidTransform{dR * st.T.R, dR * (st.T.t - o) + o + delta.tail<3>()};
    }
    ++st.iterations;
    return cost;
  };
  auto run = [&](State& st, int iterations) {
    for (int k = 0; k < iterations && !st.converged; ++k) {
      const double previous = st.cost;
      bool small = false;
      st.cost = step(st, small);
      if (small || (std::isfinite(previous) && std::abs(previous - st.cost) <= params_.tolerance * previous))
        st.converged = true;
    }
  };
  auto final_cost = [&](const RigidTransform& T) {
    double c = 0.0;
    for (const Vec3& x0 : cand) {
      const Vec3 x = T(x0);
      ref.tree->knn(x, 1, nn);
      c += approximant(x, ref.points[nn[0].index], ref.surface[nn[0].index]);
    }
    return c / static_cast<double>(cand.size());
  };

  State best;
  for (const RigidTransform& T0 : initial_transforms(ref.points, cand, params_.init)) {
    State st;
    st.T = T0;
    run(st, params_.trial_iterations);
    if (st.cost < best.cost) best = st;
  }
  // Clearly dissimilar candidates are not refined (the squared cost only falls a little more).
  if (std::sqrt(best.cost) > 2.0 * give_up_above) {
    result.transform = best.T;
    result.distance = std::sqrt(best.cost);
    result.iterations = best.iterations;
    return result;
  }
  run(best, params_.max_iterations - params_.trial_iterations);
  result.transform = best.T;
  result.converged = best.converged;
  result.iterations = best.iterations;
  double cost = final_cost(best.T);
  if (params_.distance == "symmetric") {
    // Reference points against the aligned candidate, with the candidate's own surfaces rotated along.
    Points moved(cand.size());
    for (std::size_t i = 0; i < cand.size(); ++i) moved[i] = best.T(cand[i]);
    const KdTree moved_tree(moved);
    double back = 0.0;
    for (const Vec3& q : ref.points) {
      moved_tree.knn(q, 1, nn);
      LocalSurface s = m.surface[candidate[nn[0].index]];
      s.normal = best.T.R * s.normal, s.d1 = best.T.R * s.d1, s.d2 = best.T.R * s.d2;
      back += approximant(q, moved[nn[0].index], s);
    }
    cost = 0.5 * (cost + back / static_cast<double>(ref.points.size()));
  }
  result.distance = std::sqrt(cost);
  return result;
}

}  // namespace pcsd
