#include "pcsd/similarity/ceres_point_to_plane.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace pcsd {
namespace {

/// A candidate point's current reference foot: sample q (relative to the reference origin) and its normal.
struct Correspondence {
  Vec3 q = Vec3::Zero();
  Vec3 n = Vec3::UnitZ();
};

/// r = nᵀ(R(aa) x + t − q), x relative to the candidate's centroid, q to the reference's origin.
struct PointToPlane {
  const Vec3* x;
  const Correspondence* c;
  template <class T>
  bool operator()(const T* aa, const T* t, T* r) const {
    const T p[3] = {T(x->x()), T(x->y()), T(x->z())};
    T rp[3];
    ceres::AngleAxisRotatePoint(aa, p, rp);
    r[0] = T(c->n.x()) * (rp[0] + t[0] - T(c->q.x())) + T(c->n.y()) * (rp[1] + t[1] - T(c->q.y())) +
           T(c->n.z()) * (rp[2] + t[2] - T(c->q.z()));
    return true;
  }
};

double point_to_plane(const Vec3& y, const Vec3& p, const LocalSurface& s) {
  const double d = (y - p).dot(s.normal);
  return d * d;
}

}  // namespace

std::unique_ptr<PatchMatcher::CloudModel> CeresPointToPlaneMatcher::prepare_cloud(const Points& cloud,
                                                                                 const KdTree& tree, double sigma,
                                                                                 int threads) const {
  return std::make_unique<SurfaceCloud>(cloud, local_surfaces(cloud, tree, params_.curvature_neighbours, threads), sigma);
}

std::unique_ptr<PatchMatcher::Reference> CeresPointToPlaneMatcher::prepare(const CloudModel& model,
                                                                          const std::vector<Index>& reference) const {
  return make_surface_patch(static_cast<const SurfaceCloud&>(model), reference);
}

Alignment CeresPointToPlaneMatcher::align(const CloudModel& model, const Reference& reference,
                                          const std::vector<Index>& candidate, double give_up_above) const {
  const auto& m = static_cast<const SurfaceCloud&>(model);
  const auto& ref = static_cast<const SurfacePatch&>(reference);
  Alignment result;
  if (candidate.size() < 3 || ref.points.size() < 3) return result;
  Points cand(candidate.size());
  Vec3 centre = Vec3::Zero();
  for (std::size_t i = 0; i < candidate.size(); ++i) cand[i] = m.cloud[candidate[i]], centre += cand[i];
  centre /= static_cast<double>(cand.size());
  // Ceres works in units of the patch's extent: its tolerances and trust region are plain numbers, and
  // the rotation is one, so lengths in model units would make the solve depend on the cloud's units.
  const double L = std::max(ref.extent, 1e-300);
  Points centred(cand.size());
  for (std::size_t i = 0; i < cand.size(); ++i) centred[i] = (cand[i] - centre) / L;
  const Vec3 o = ref.origin;

  // y = R(aa) (x − centre) + o + L t: both patches centred, so the blocks are well conditioned anywhere.
  double aa[3] = {0, 0, 0}, t[3] = {0, 0, 0};
  std::vector<Correspondence> corr(cand.size());
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  const double scale = params_.loss_scale * (m.sigma > 0.0 ? m.sigma / L : 0.01);
  std::unique_ptr<ceres::LossFunction> loss;
  if (params_.loss == "huber") loss = std::make_unique<ceres::HuberLoss>(scale);
  if (params_.loss == "cauchy") loss = std::make_unique<ceres::CauchyLoss>(scale);
  for (std::size_t i = 0; i < cand.size(); ++i)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointToPlane, 1, 3, 3>(new PointToPlane{&centred[i], &corr[i]}),
                             loss.get(), aa, t);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = params_.solver_iterations;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.num_threads = 1;

  // One outer iteration: re-associate each candidate point with its nearest reference sample, then let
  // Ceres minimise the (robust) point-to-plane cost for these correspondences.
  auto step = [&](IcpState& st, bool& small) {
    double cost = 0.0;
    for (std::size_t i = 0; i < cand.size(); ++i) {
      const Vec3 x = st.T(cand[i]);
      const Index j = ref.tree->nearest(x).index;
      corr[i].q = (ref.points[j] - o) / L;
      corr[i].n = ref.surface[j].normal;
      // The cost Ceres minimises: the robust loss of the squared residual, back in model units.
      const double r = corr[i].n.dot(x - ref.points[j]) / L;
      double rho[3] = {r * r, 1.0, 0.0};
      if (loss) loss->Evaluate(r * r, rho);
      cost += L * L * rho[0];
    }
    cost /= static_cast<double>(cand.size());
    const Eigen::AngleAxisd start(st.T.R);
    const Vec3 w = start.angle() * start.axis(), shift = (st.T(centre) - o) / L;
    for (int d = 0; d < 3; ++d) aa[d] = w[d], t[d] = shift[d];
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    const Vec3 w_new(aa[0], aa[1], aa[2]), t_new = L * Vec3(t[0], t[1], t[2]);
    if (!w_new.allFinite() || !t_new.allFinite()) {
      small = true;
      return cost;
    }
    const Mat3 R = rotation_from_vector(w_new);
    const RigidTransform next{R, o + t_new - R * centre};
    small = Eigen::AngleAxisd(next.R * st.T.R.transpose()).angle() < 1e-9 &&
            (next.t - st.T.t).norm() < 1e-9 * L;
    st.T = next;
    return cost;
  };
  const IcpState best = run_icp(params_, initial_transforms(ref.points, cand, params_.init), give_up_above, step);
  result.transform = best.T;
  result.converged = best.converged;
  result.iterations = best.iterations;
  if (!best.converged) {
    result.distance = std::sqrt(best.cost);
    return result;
  }
  double cost = 0.0;
  for (const Vec3& x0 : cand) {
    const Vec3 x = best.T(x0);
    const Index j = ref.tree->nearest(x).index;
    cost += point_to_plane(x, ref.points[j], ref.surface[j]);
  }
  cost /= static_cast<double>(cand.size());
  if (params_.distance == "symmetric") cost = 0.5 * (cost + reverse_cost(m, ref, candidate, best.T, point_to_plane));
  result.distance = std::sqrt(cost);
  return result;
}

}  // namespace pcsd
