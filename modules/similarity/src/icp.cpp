#include "pcsd/similarity/icp.hpp"

#include "pcsd/core/geometry.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace pcsd {

std::vector<RigidTransform> initial_transforms(const Points& reference, const Points& candidate,
                                               const std::string& init) {
  const Frame fr = principal_frame(reference), fc = principal_frame(candidate);
  std::vector<RigidTransform> out;
  out.push_back({Mat3::Identity(), fr.centroid - fc.centroid});
  if (init != "pca") return out;
  for (const double s0 : {1.0, -1.0})
    for (const double s1 : {1.0, -1.0}) {
      // Flipping two axes keeps the rotation proper: diag(s0, s1, s0·s1).
      const Vec3 flips(s0, s1, s0 * s1);
      RigidTransform T;
      T.R = fr.axes * flips.asDiagonal() * fc.axes.transpose();
      T.t = fr.centroid - T.R * fc.centroid;
      out.push_back(T);
    }
  return out;
}

Mat3 rotation_from_vector(const Vec3& w) {
  const double angle = w.norm();
  if (angle < 1e-300) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

std::unique_ptr<SurfacePatch> make_surface_patch(const SurfaceCloud& model, const std::vector<Index>& indices) {
  auto ref = std::make_unique<SurfacePatch>();
  ref->points.reserve(indices.size());
  for (const Index i : indices) {
    ref->points.push_back(model.cloud[i]);
    ref->surface.push_back(model.surface[i]);
    ref->origin += model.cloud[i];
  }
  if (!indices.empty()) ref->origin /= static_cast<double>(indices.size());
  for (const Vec3& p : ref->points) ref->extent = std::max(ref->extent, (p - ref->origin).norm());
  ref->tree = std::make_unique<KdTree>(ref->points);
  return ref;
}

IcpState run_icp(const IcpSettings& settings, const std::vector<RigidTransform>& guesses, double give_up_above,
                 const std::function<double(IcpState&, bool& small)>& step) {
  // `step` reports the cost at the transform it started from. ICP on nearest-sample correspondences can
  // settle into a cycle between correspondence sets instead of a fixed point, so the best transform seen
  // is kept, and three steps without improving on it count as convergence.
  auto run = [&](IcpState& st, int iterations) {
    int stalled = 0;
    for (int k = 0; k < iterations && !st.converged; ++k) {
      const RigidTransform from = st.T;
      const double previous = st.cost;
      bool small = false;
      const double cost = step(st, small);
      ++st.iterations;
      if (cost < st.best_cost) {
        stalled = 0;
        st.best_cost = cost;
        st.best_T = from;
      } else {
        ++stalled;
      }
      st.cost = cost;
      if (small || stalled >= 3 || (std::isfinite(previous) && std::abs(previous - cost) <= settings.tolerance * previous))
        st.converged = true;
    }
  };
  // The last step's own transform was never evaluated: end on the best one that was.
  auto finish = [](IcpState& st) {
    st.T = st.best_T;
    st.cost = st.best_cost;
    return st;
  };
  IcpState best;
  for (const RigidTransform& T0 : guesses) {
    IcpState st;
    st.T = T0;
    run(st, settings.trial_iterations);
    if (st.best_cost < best.best_cost) best = st;
  }
  // Clearly dissimilar candidates are not refined (the squared cost only falls a little more).
  if (std::sqrt(best.best_cost) > 2.0 * give_up_above) {
    best.converged = false;
    return finish(best);
  }
  run(best, settings.max_iterations - settings.trial_iterations);
  return finish(best);
}

double reverse_cost(const SurfaceCloud& model, const SurfacePatch& ref, const std::vector<Index>& candidate,
                    const RigidTransform& T,
                    const std::function<double(const Vec3&, const Vec3&, const LocalSurface&)>& measure) {
  Points moved(candidate.size());
  for (std::size_t i = 0; i < candidate.size(); ++i) moved[i] = T(model.cloud[candidate[i]]);
  const KdTree moved_tree(moved);
  double cost = 0.0;
  for (const Vec3& q : ref.points) {
    const Index j = moved_tree.nearest(q).index;
    LocalSurface s = model.surface[candidate[j]];
    s.normal = T.R * s.normal, s.d1 = T.R * s.d1, s.d2 = T.R * s.d2;
    cost += measure(q, moved[j], s);
  }
  return cost / static_cast<double>(ref.points.size());
}

}  // namespace pcsd
