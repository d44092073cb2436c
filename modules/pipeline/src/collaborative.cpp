#include "pcsd/pipeline/collaborative.hpp"
#include "pcsd/pipeline/coefficient_noise.hpp"
#include "pcsd/pipeline/patch_descriptor.hpp"

#include "pcsd/aggregation/weighted_mean.hpp"
#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/local_fit.hpp"

#include <Eigen/Eigenvalues>
#include "pcsd/core/parallel.hpp"
#include "pcsd/core/random.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <unordered_set>

namespace pcsd {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// For each column of P, how many columns (itself included) lie within r of it, by a sweep along the
/// first row (the collaborative patch's widest axis): on a few hundred points, cheaper than building a
/// k-d tree per group and querying it per point, and the same counts.
std::vector<std::size_t> neighbours_within(const Eigen::Matrix3Xd& P, double r) {
  const std::size_t n = static_cast<std::size_t>(P.cols());
  std::vector<Eigen::Index> order(n);
  for (std::size_t c = 0; c < n; ++c) order[c] = static_cast<Eigen::Index>(c);
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return P(0, a) < P(0, b); });
  std::vector<std::size_t> count(n, 1);
  const double r2 = r * r;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n && P(0, order[b]) - P(0, order[a]) <= r; ++b)
      if ((P.col(order[a]) - P.col(order[b])).squaredNorm() <= r2) {
        ++count[static_cast<std::size_t>(order[a])];
        ++count[static_cast<std::size_t>(order[b])];
      }
  return count;
}

/// One member of a collaborative group (eq. 2): a patch and the transform placing it on the reference.
struct Member {
  Index centre;
  std::vector<Index> points;
  RigidTransform transform;
  double distance;
};

/// One estimate of one point by one group, with its aggregation weight.
struct Estimate {
  Index point;
  Vec3 position;
  double weight;
};

struct GroupResult {
  std::vector<Estimate> estimates;
  std::size_t members = 0;         ///< including the reference
  std::size_t points = 0;          ///< in the collaborative patch: the member patches' sizes summed
  double member_distance_sum = 0;  ///< over accepted members other than the reference
  bool skipped = false;            ///< too few points in the reference patch
  bool failed = false;             ///< the numerics failed; the group is dropped
  std::size_t dropped = 0;         ///< estimates dropped as implausible (moved too far)
  bool boundary = false;           ///< estimated by the linear (boundary) estimator
  double support_fraction = 1.0;   ///< share of the collaborative patch in the support
  double t_matching = 0, t_spectral = 0;
};

/// What a phase works on: `guide` for matching, frames and the basis; `signal` (the noisy coordinates)
/// is what is shrunk; `oracle` is the previous estimate for phase II.
struct PhaseData {
  const Points& guide;
  const Points& signal;
  const Points* oracle;
  double sigma;
  double spacing;  ///< the length unit of `spacing` settings: the input's median point spacing
};

class Phase {
 public:
  Phase(const PhaseStages& stages, const PhaseData& data, int index, const RunContext& ctx, int pass = 1)
      : st_(stages), data_(data), index_(index), pass_(pass), ctx_(ctx), tree_(data.guide) {}

  Points run();

 private:
  GroupResult process(Index seed) const;
  std::string name() const {
    return "phase" + std::to_string(index_ + 1) + (pass_ > 1 ? "_pass" + std::to_string(pass_) : "");
  }
  std::string key(const char* what) const { return name() + "." + what; }

  const PhaseStages& st_;
  const PhaseData& data_;
  int index_;
  int pass_;  ///< phase II's passes (pipeline.phase2_passes) after the first are recorded apart
  const RunContext& ctx_;
  KdTree tree_;
  double r0_ = 0, mu_ = 0, spacing_ = 0;
  std::unique_ptr<PatchMatcher> matcher_;
  std::unique_ptr<PatchMatcher::CloudModel> model_;
  std::unique_ptr<Laplacian> laplacian_;
  std::unique_ptr<Shrinkage> shrinkage_;
  std::unique_ptr<Aggregation> aggregation_;
  std::unique_ptr<SupportEstimator> support_;
  std::vector<PatchDescriptor> descriptors_;  ///< per guide point, when pre-selection is on
  bool on_boundary(const std::vector<Index>& patch, Index seed) const;
};

Points Phase::run() {
  const auto t_start = Clock::now();
  const Points& guide = data_.guide;
  const std::size_t n = guide.size();
  RunSummary* summary = ctx_.summary;
  // The input's spacing, not the guide's: smoothing clusters points and would shrink every radius.
  spacing_ = data_.spacing;
  if (!(spacing_ > 0.0) || n < 3) {
    if (summary) summary->set(key("note"), std::string("degenerate cloud (all points coincide): left as is"));
    return guide;
  }
  r0_ = st_.patch.radius * (st_.patch.radius_units == "spacing" ? spacing_ : 1.0);
  const GroupSettings& group = st_.similarity.common;
  mu_ = group.mu * (group.mu_units == "sigma" ? data_.sigma : 1.0);

  matcher_ = st_.similarity.stage.make();
  laplacian_ = st_.laplacian.stage.make();
  shrinkage_ = st_.shrinkage.make();
  aggregation_ = st_.aggregation.make();
  support_ = st_.support.make();
  if (shrinkage_->needs_oracle() && !data_.oracle)
    throw ConfigError("phase" + std::to_string(index_ + 1) + ".shrinkage: '" + st_.shrinkage.type +
                      "' needs a previous estimate as its oracle; use it in phase 2");
  {
    StageTimer timer(summary, key("surface"));
    model_ = matcher_->prepare_cloud(guide, tree_, data_.sigma, ctx_.threads);
  }
  if (group.preselect > 0 && group.max_group > 1) {
    StageTimer timer(summary, key("descriptors"));
    descriptors_ = patch_descriptors(guide, tree_, r0_, ctx_.threads, group.descriptor_scale == "cloud");
  }
  const auto sampler = st_.sampling.make();

  const std::string stage = "phase " + std::to_string(index_ + 1) + " groups" +
                            (pass_ > 1 ? " (pass " + std::to_string(pass_) + ")" : "");  // for on_progress
  WeightedMean mean(n);
  std::vector<Index> seeds;
  std::size_t groups = 0, skipped = 0, failed = 0, members = 0, extra_members = 0, boundary = 0, dropped = 0;
  std::size_t largest = 0, columns = 0;
  double member_distance = 0, t_matching = 0, t_spectral = 0, t_sampling = 0, support = 0;
  for (;;) {
    const auto t0 = Clock::now();
    const SeedState state{guide, tree_, r0_, seeds, mean.weight_sum(), mean.weight_sq_sum(), ctx_.seed, ctx_.threads};
    const std::vector<Index> batch = sampler->next(state);
    t_sampling += seconds_since(t0);
    if (batch.empty()) break;
    // Groups are processed a chunk at a time and reduced in seed order, so the output does not depend on
    // the thread count, and only one chunk's estimates (~400 × 40 bytes per group) are held at once,
    // not a whole cloud's.
    constexpr std::size_t kChunk = 1024;
    std::vector<GroupResult> results;
    const std::size_t planned = seeds.size() + batch.size();
    for (std::size_t begin = 0; begin < batch.size(); begin += kChunk) {
      const std::size_t count = std::min(kChunk, batch.size() - begin);
      results.assign(count, GroupResult{});
      std::atomic<std::size_t> done{seeds.size()};
      parallel_for(count, ctx_.threads, [&](std::size_t b) {
        results[b] = process(batch[begin + b]);
        if (ctx_.on_progress) ctx_.on_progress(stage, ++done, planned);
      });
      for (std::size_t b = 0; b < count; ++b) {
        const GroupResult& g = results[b];
        seeds.push_back(batch[begin + b]);
        t_matching += g.t_matching, t_spectral += g.t_spectral;
        if (g.skipped) ++skipped;
        largest = std::max(largest, g.points);
        if (g.failed) ++failed;
        if (g.skipped || g.failed) continue;
        ++groups;
        boundary += g.boundary ? 1 : 0;
        support += g.support_fraction;
        members += g.members;
        columns += g.points;
        extra_members += g.members - 1;
        member_distance += g.member_distance_sum;
        dropped += g.dropped;
        for (const Estimate& e : g.estimates) mean.add(e.point, e.position, e.weight);
      }
    }
  }
  std::size_t without = 0;
  const Points out = mean.result(guide, &without);  // no estimate: this phase's guide (the pilot in phase I)
  if (summary) {
    summary->set(key("r0"), r0_);
    summary->set(key("mu"), mu_);
    summary->set(key("seeds"), static_cast<long long>(seeds.size()));
    summary->set(key("groups"), static_cast<long long>(groups));
    summary->set(key("mean_group_size"), groups ? static_cast<double>(members) / groups : 0.0);
    summary->set(key("mean_member_distance"), extra_members ? member_distance / extra_members : 0.0);
    summary->set(key("mean_support_fraction"), groups ? support / groups : 0.0);
    summary->set(key("mean_group_points"), groups ? static_cast<double>(columns) / groups : 0.0);
    summary->set(key("largest_group_points"), static_cast<long long>(largest));
    summary->set(key("boundary_groups"), static_cast<long long>(boundary));
    summary->set(key("skipped_groups"), static_cast<long long>(skipped));
    summary->set(key("failed_groups"), static_cast<long long>(failed));
    summary->set(key("dropped_estimates"), static_cast<long long>(dropped));
    summary->set(key("points_without_estimate"), static_cast<long long>(without));
    summary->add_time(key("sampling"), t_sampling);
    summary->add_time(key("matching_cpu"), t_matching);
    summary->add_time(key("spectral_cpu"), t_spectral);
    summary->add_time(key("wall"), seconds_since(t_start));
  }
  return out;
}

/// A seed on the surface's boundary (open surfaces, scan borders): seen from the seed, its patch's points
/// leave an angular gap wider than `max_gap` in the patch's tangent plane.
bool Phase::on_boundary(const std::vector<Index>& patch, Index seed) const {
  const Points& guide = data_.guide;
  const Frame f = principal_frame(guide, patch);
  std::vector<double> angles;
  for (const Index i : patch) {
    const Vec3 d = guide[i] - guide[seed];
    const double u = d.dot(f.axes.col(0)), v = d.dot(f.axes.col(1));
    if (u * u + v * v > 0.01 * r0_ * r0_) angles.push_back(std::atan2(v, u));
  }
  if (angles.size() < 3) return true;
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * 3.14159265358979323846 - angles.back();
  for (std::size_t k = 1; k < angles.size(); ++k) gap = std::max(gap, angles[k] - angles[k - 1]);
  // A sparse interior patch can leave a wide gap by chance; a boundary also pushes the patch's centroid
  // away from the seed (by 4r0/3π ≈ 0.42 r0 for a straight boundary).
  const Vec3 offset = f.centroid - guide[seed];
  const double lateral = std::hypot(offset.dot(f.axes.col(0)), offset.dot(f.axes.col(1)));
  return gap > st_.boundary.max_gap * 3.14159265358979323846 / 180.0 && lateral > st_.boundary.min_offset * r0_;
}

GroupResult Phase::process(Index seed) const {
  GroupResult result;
  const Points& guide = data_.guide;
  const auto t0 = Clock::now();
  std::vector<Neighbor> nn;
  const std::size_t min_points = static_cast<std::size_t>(st_.patch.min_points);
  const bool grow = st_.patch.sparse == "grow";
  const std::size_t max_points = static_cast<std::size_t>(st_.patch.max_points);
  auto patch = [&](Index centre) {
    tree_.radius(guide[centre], r0_, nn);
    // Where the cloud is sparser than its median spacing (coarse or unevenly meshed models), a ball of r0
    // holds too few points to estimate from; skipped, its points kept the pilot's position (camel at 0.5%
    // noise: 16% of the points). Grown to the nearest points instead, r0 adapts to the local spacing.
    if (grow && nn.size() < min_points) tree_.knn(guide[centre], min_points, nn);
    // A dense region of an unevenly sampled cloud (or one the pilot has drawn together) can hold tens
    // of times the median count within r0, and its group ten thousand points (camel, mannequin-devil).
    if (max_points && nn.size() > max_points) tree_.knn(guide[centre], max_points, nn);
    std::vector<Index> idx(nn.size());
    for (std::size_t i = 0; i < nn.size(); ++i) idx[i] = nn[i].index;
    return idx;
  };
  std::vector<Member> group{{seed, patch(seed), RigidTransform{}, 0.0}};
  if (group[0].points.size() < min_points) {
    result.skipped = true;
    return result;
  }
  const GroupSettings& settings = st_.similarity.common;
  if (settings.max_group > 1) {
    // Candidates: the patches centred at the W nearest points of the seed (Section 2.1).
    const auto reference = matcher_->prepare(*model_, group[0].points);
    std::vector<Neighbor> window;
    tree_.knn(guide[seed], static_cast<std::size_t>(settings.window), window);
    if (settings.preselect > 0 && window.size() > static_cast<std::size_t>(settings.preselect)) {
      // Keep the candidates whose descriptor is nearest the reference's (ties: nearer, lower index).
      std::vector<std::pair<double, std::size_t>> order(window.size());
      const PatchDescriptor scale =
          settings.descriptor_scale == "window" ? window_scales(descriptors_, window) : PatchDescriptor{1, 1, 1, 1, 1};
      for (std::size_t k = 0; k < window.size(); ++k)
        order[k] = {descriptor_distance2(descriptors_[seed], descriptors_[window[k].index], scale), k};
      std::partial_sort(order.begin(), order.begin() + settings.preselect, order.end());
      std::vector<Neighbor> kept;
      for (int k = 0; k < settings.preselect; ++k) kept.push_back(window[order[static_cast<std::size_t>(k)].second]);
      window.swap(kept);
    }
    std::vector<Member> accepted;
    for (const Neighbor& w : window) {
      if (w.index == seed) continue;
      std::vector<Index> points = patch(w.index);
      if (points.size() < min_points) continue;
      const Alignment a = matcher_->align(*model_, *reference, points, mu_);
      if (a.converged && a.distance < mu_ && a.transform.R.allFinite() && a.transform.t.allFinite())
        accepted.push_back({w.index, std::move(points), a.transform, a.distance});
    }
    std::sort(accepted.begin(), accepted.end(), [](const Member& a, const Member& b) {
      return a.distance < b.distance || (a.distance == b.distance && a.centre < b.centre);
    });
    if (accepted.size() > static_cast<std::size_t>(settings.max_group - 1))
      accepted.resize(static_cast<std::size_t>(settings.max_group - 1));
    for (auto& m : accepted) {
      result.member_distance_sum += m.distance;
      group.push_back(std::move(m));
    }
  }
  result.members = group.size();
  const auto t1 = Clock::now();
  result.t_matching = std::chrono::duration<double>(t1 - t0).count();

  // The collaborative patch: every member's points mapped onto the reference (Section 2.1), each column
  // remembering its source point and member. Neighbouring members overlap (fandisk at σ = 0.01: a group's
  // 394 columns come from 140 points); with `patch.shared: once` a point enters only with the first member
  // that holds it (the seed, then members by patch distance), so its noise enters the estimate once.
  if (st_.patch.shared == "once") {
    std::unordered_set<Index> seen;
    for (Member& m : group)
      m.points.erase(std::remove_if(m.points.begin(), m.points.end(), [&](Index i) { return !seen.insert(i).second; }),
                     m.points.end());
  }
  std::size_t N = 0;
  for (const Member& m : group) N += m.points.size();
  result.points = N;
  Eigen::Matrix3Xd G(3, static_cast<Eigen::Index>(N)), F(3, G.cols()), O(3, data_.oracle ? G.cols() : 0);
  std::vector<Index> source(N);
  std::vector<std::size_t> member(N);
  {
    Eigen::Index c = 0;
    for (std::size_t j = 0; j < group.size(); ++j)
      for (const Index i : group[j].points) {
        const RigidTransform& T = group[j].transform;
        G.col(c) = T(guide[i]);
        F.col(c) = T(data_.signal[i]);
        if (data_.oracle) O.col(c) = T((*data_.oracle)[i]);
        source[static_cast<std::size_t>(c)] = i;
        member[static_cast<std::size_t>(c)] = j;
        ++c;
      }
  }
  // Local frame (Algorithm 1, step 6): PCA of the collaborative patch; coordinates (x̃, ỹ, z̃), z̃ normal.
  const Vec3 centroid = G.rowwise().mean();
  const Eigen::Matrix3d cov = (G.colwise() - centroid) * (G.colwise() - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Mat3 E;
  E << eig.eigenvectors().col(2), eig.eigenvectors().col(1), eig.eigenvectors().col(0);
  const Eigen::Matrix3Xd Gall = E.transpose() * (G.colwise() - centroid);
  const Eigen::Matrix3Xd Fall = E.transpose() * (F.colwise() - centroid);

  // The support: the columns the estimator works on (the seed is column 0, nearest its own patch centre).
  const std::vector<Eigen::Index> keep = support_->select(Gall, Fall, 0, data_.sigma);
  const Eigen::Index n = static_cast<Eigen::Index>(keep.size());
  Eigen::Matrix3Xd Gl(3, n), Fl(3, n), Ol(3, data_.oracle ? n : 0);
  std::vector<Index> kept_source(keep.size());
  std::vector<std::size_t> kept_member(keep.size());
  for (Eigen::Index c = 0; c < n; ++c) {
    const Eigen::Index from = keep[static_cast<std::size_t>(c)];
    Gl.col(c) = Gall.col(from);
    Fl.col(c) = Fall.col(from);
    if (data_.oracle) Ol.col(c) = E.transpose() * (O.col(from) - centroid);
    kept_source[static_cast<std::size_t>(c)] = source[static_cast<std::size_t>(from)];
    kept_member[static_cast<std::size_t>(c)] = member[static_cast<std::size_t>(from)];
  }
  result.support_fraction = static_cast<double>(n) / static_cast<double>(N);

  Eigen::Matrix3Xd estimate(3, n);
  double quality[3] = {1, 1, 1};
  double variance = 0.0;  // of the normal coordinate's estimate, averaged over the support
  const bool blend = st_.estimate.blend == "sure";
  const double s2 = data_.sigma * data_.sigma, nd = static_cast<double>(n);
  // Noise variance of f + α(f̂ − f) per point: (1 − α)²σ² + 2α(1 − α) tr(HC)/n + α² var(f̂).
  auto blended_variance = [&](double alpha, double trace_hc, double var_hat) {
    return (1 - alpha) * (1 - alpha) * s2 + 2 * alpha * (1 - alpha) * trace_hc / nd + alpha * alpha * var_hat;
  };
  if (st_.boundary.estimator == "linear" && on_boundary(group[0].points, seed)) {
    // Section 2.2, "Handling boundaries": a plane fit instead of the spectral estimator, whose basis is
    // unreliable there. Tangential coordinates are kept; the normal one is the fitted plane's height.
    result.boundary = true;
    Eigen::MatrixXd A(n, 3);
    A << Eigen::VectorXd::Ones(n), Fl.row(0).transpose(), Fl.row(1).transpose();
    const Eigen::Vector3d plane = A.colPivHouseholderQr().solve(Eigen::VectorXd(Fl.row(2).transpose()));
    estimate.topRows(2) = Fl.topRows(2);
    estimate.row(2) = (A * plane).transpose();
    // 3 parameters: tr H = 3 (the leverages' sum), and var(f̂) = 3σ²/n on average.
    variance = 3.0 * s2 / nd;
    if (blend) {
      const double alpha = sure_blend((Fl.row(2) - estimate.row(2)).squaredNorm(), nd * s2, 3.0 * s2);
      estimate.row(2) = Fl.row(2) + alpha * (estimate.row(2) - Fl.row(2));
      variance = blended_variance(alpha, 3.0 * s2, variance);
    }
  } else {
    try {
      const SpectralBasis basis = spectral_basis(laplacian_->build(Gl), st_.laplacian.common);
      std::vector<Mat3> rotations(group.size());
      for (std::size_t j = 0; j < group.size(); ++j) rotations[j] = group[j].transform.R;
      const Eigen::Matrix3Xd noise = coefficient_noise(basis, kept_source, kept_member, rotations, E, data_.sigma);
      for (int d = 0; d < 3; ++d) {
        const Eigen::VectorXd f = Fl.row(d).transpose();
        const Eigen::VectorXd coeff = basis.coefficients(f);
        Eigen::VectorXd oracle_coeff;
        if (data_.oracle) oracle_coeff = basis.coefficients(Ol.row(d).transpose());
        const Eigen::VectorXd coeff_sigma = noise.row(d).transpose();
        const Eigen::VectorXd shrunk = shrinkage_->apply(coeff, data_.oracle ? &oracle_coeff : nullptr, coeff_sigma);
        Eigen::VectorXd f_hat = basis.vectors * shrunk;  // eq. (4)
        const Eigen::VectorXd gain = (coeff.array() != 0.0).select(shrunk.array() / coeff.array(), 0.0);
        if (d == 2) variance = estimate_noise_variance(basis, gain, coeff_sigma);
        if (blend) {
          const double trace_hc = estimate_noise_trace(basis, gain, coeff_sigma);
          const double alpha = sure_blend((f - f_hat).squaredNorm(), nd * s2, trace_hc);
          f_hat = f + alpha * (f_hat - f);
          if (d == 2) variance = blended_variance(alpha, trace_hc, variance);
        }
        estimate.row(d) = f_hat.transpose();
        const double norm = f.norm();
        quality[d] = norm > 0.0 ? f_hat.norm() / norm : 1.0;  // eq. (7)
      }
    } catch (const Error&) {
      result.failed = true;
      result.t_spectral = seconds_since(t1);  // a solve that fails can be the slowest: it runs out of restarts
      return result;
    }
  }
  // A group whose numerics failed is dropped (and counted) rather than emitted.
  if (!estimate.allFinite()) {
    result.failed = true;
    result.t_spectral = seconds_since(t1);
    return result;
  }
  // No point's estimate should move by more than the patch size plus the noise. Those that do are dropped
  // one by one (and counted): on the fringe of a very large collaborative patch (configs/paper.yaml, ~3·10⁴
  // points) K eigenvectors cannot follow the tangential coordinates, while the rest of the group is sound.
  const double max_move = r0_ + 5.0 * data_.sigma;
  // Density of the support around each point (for the inverse-density weight).
  const std::vector<std::size_t> density = neighbours_within(Gl, spacing_);

  result.estimates.reserve(static_cast<std::size_t>(n));
  EstimateInfo info;
  info.patch_radius = r0_;
  info.sigma = data_.sigma;
  info.quality_normal = quality[2];
  info.quality_product = quality[0] * quality[1] * quality[2];
  info.noise_variance = variance;
  std::vector<RigidTransform> back(group.size());
  for (std::size_t j = 0; j < group.size(); ++j) back[j] = group[j].transform.inverse();
  for (Eigen::Index c = 0; c < n; ++c) {
    const std::size_t j = kept_member[static_cast<std::size_t>(c)];
    const Index i = kept_source[static_cast<std::size_t>(c)];
    if ((estimate.col(c) - Fl.col(c)).norm() > max_move) {
      ++result.dropped;
      continue;
    }
    info.density = static_cast<double>(density[static_cast<std::size_t>(c)]);
    info.distance_to_centre = (guide[i] - guide[group[j].centre]).norm();
    info.member_distance = group[j].distance;
    info.in_reference = j == 0;
    const double w = aggregation_->weight(info);
    // Back to the point's own place (Algorithm 1, step 8).
    if (w > 0.0) result.estimates.push_back({i, back[j](centroid + E * estimate.col(c)), w});
  }
  result.t_spectral = seconds_since(t1);
  return result;
}

}  // namespace

CollaborativeDenoiser::CollaborativeDenoiser(CollaborativeParams params) : params_(std::move(params)) {}

double CollaborativeDenoiser::subset_fraction(double spacing, double sigma, std::size_t points) const {
  if (!(params_.pipeline.thin > 0.0) || !(sigma > 0.0)) return 1.0;
  const double total = static_cast<double>(points);
  const double keep = std::max(std::pow(spacing / (params_.pipeline.thin * sigma), 2),
                               static_cast<double>(params_.pipeline.thin_min_points) / total);
  return keep < 1.0 && keep * total > 4 * kProjectionPoints ? keep : 1.0;
}

std::vector<Index> CollaborativeDenoiser::subset(const Cloud& cloud, double keep, std::uint64_t seed) {
  // A random subset, not an even (Poisson-disk) one: in the noise's slab the points far from the
  // surface have the fewest neighbours, so a spacing rule keeps them first (fandisk, 5·10⁴ samples at 2%:
  // MSE 1.44e-4 against 8.7e-5 for a random subset). Drawn by each point's coordinates, so that a tile
  // of the cloud keeps the same points.
  std::vector<Index> chosen;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (point_uniform(seed ^ 0x7417, cloud.points[i]) < keep) chosen.push_back(static_cast<Index>(i));
  return chosen;
}

Points CollaborativeDenoiser::denoise(const Cloud& noisy, const RunContext& context) const {
  RunContext ctx = context;
  if (!(ctx.sigma > 0.0)) {
    StageTimer timer(ctx.summary, "sigma_estimate");
    const KdTree tree(noisy.points);
    ctx.sigma = estimate_noise_sigma(noisy.points, tree, ctx.threads);
    if (ctx.summary) ctx.summary->set("sigma_estimated", ctx.sigma);
  }
  if (!(ctx.sigma > 0.0)) return noisy.points;  // no measurable noise (or a degenerate cloud): nothing to do
  double spacing = ctx.spacing;
  if (!(spacing > 0.0)) {
    const KdTree tree(noisy.points);
    spacing = median_spacing(noisy.points, tree, ctx.threads);
  }
  if (ctx.summary) ctx.summary->set("spacing", spacing);
  // Where the spacing is far below σ, every size tied to it (r0, the window) shrinks against the noise: a
  // patch holds too little surface to tell shape from noise, and the run costs more per unit of area. A
  // subset at spacing thin·σ carries the surface; the other points only need their noise removed, which
  // projecting them onto the denoised subset does (the error is along the normal; eq. 11 measures no
  // tangential error).
  const double keep = subset_fraction(spacing, ctx.sigma, ctx.cloud_points ? ctx.cloud_points : noisy.size());
  if (keep >= 1.0) return run(noisy, ctx, spacing);
  const std::vector<Index> chosen = subset(noisy, keep, ctx.seed);
  if (chosen.size() < kProjectionPoints) return run(noisy, ctx, spacing);  // a tile too small to hold a subset
  Cloud subset;
  for (const Index i : chosen) {
    subset.points.push_back(noisy.points[i]);
    if (noisy.has_normals()) subset.normals.push_back(noisy.normals[i]);
  }
  double subset_spacing = ctx.subset_spacing;
  if (!(subset_spacing > 0.0)) {
    const KdTree tree(subset.points);
    subset_spacing = median_spacing(subset.points, tree, ctx.threads);
  }
  if (ctx.summary) {
    ctx.summary->set("thin.points", static_cast<long long>(chosen.size()));
    ctx.summary->set("thin.spacing", subset_spacing);
  }
  const Points denoised = run(subset, ctx, subset_spacing);
  StageTimer timer(ctx.summary, "thin.projection");
  Points out(noisy.size());
  std::vector<char> done(noisy.size(), 0);
  for (std::size_t j = 0; j < chosen.size(); ++j) out[chosen[j]] = denoised[j], done[chosen[j]] = 1;
  const KdTree tree(denoised);
  parallel_for(
      noisy.size(), ctx.threads,
      [&](std::size_t i) {
        if (!done[i]) out[i] = project_knn_quadric(denoised, tree, noisy.points[i], kProjectionPoints);
      },
      256);
  return out;
}

double CollaborativeDenoiser::prepare_tiles(const Cloud& cloud, RunContext& ctx, std::string& why) const {
  if (!(ctx.sigma > 0.0)) {
    why = "tiled runs need σ (noise.sigma, or `auto` estimated on the whole cloud first)";
    return -1.0;
  }
  if (!(ctx.spacing > 0.0)) {
    const KdTree tree(cloud.points);
    ctx.spacing = median_spacing(cloud.points, tree, ctx.threads);
  }
  ctx.cloud_points = cloud.size();
  double s = ctx.spacing;  // the spacing the method runs at
  double reach = 0.0;
  Cloud working;
  const double keep = subset_fraction(ctx.spacing, ctx.sigma, cloud.size());
  const std::vector<Index> chosen = keep < 1.0 ? subset(cloud, keep, ctx.seed) : std::vector<Index>{};
  if (chosen.size() >= kProjectionPoints) {
    for (const Index i : chosen) working.points.push_back(cloud.points[i]);
    const KdTree tree(working.points);
    ctx.subset_spacing = s = median_spacing(working.points, tree, ctx.threads);
    reach += 2.0 * std::sqrt(kProjectionPoints / 3.14159265358979323846) * s;  // the projection's fit
  }
  if (params_.pilot.type == "pcsd") {
    why = "pilot.type: a pcsd pilot does not run tiled; use mls";
    return -1.0;
  }
  RunContext pilot_ctx = ctx;
  pilot_ctx.spacing = s;
  const double pilot = params_.pilot.make()->prepare_tiles(chosen.empty() ? cloud : working, pilot_ctx, why);
  if (pilot < 0.0) {
    why = "pilot (" + params_.pilot.type + "): " + why;
    return -1.0;
  }
  reach += pilot;
  // Sizes below that depend on the local density are taken at twice their value for an even sampling
  // (W points lie within √(W/π) spacings); a cloud sparser than that in places needs a wider halo.
  auto disc = [&](double points) { return 2.0 * std::sqrt(points / 3.14159265358979323846) * s; };
  // pipeline.outliers reads three rounds of k nearest: a point's neighbours, their fits' points, and
  // those points' own neighbourhoods (project_outliers).
  if (params_.pipeline.outliers > 0.0) reach += 3.0 * disc(kProjectionPoints + 1);
  const int passes = params_.pipeline.phases == 2 ? 1 + params_.pipeline.phase2_passes : 1;
  for (int pass = 0; pass < passes; ++pass) {
    const int k = std::min(pass, 1);
    const PhaseStages& st = params_.phases[static_cast<std::size_t>(k)];
    const std::string where = "phase" + std::to_string(k + 1) + ".sampling";
    const double block = st.sampling.type == "fps" ? st.sampling.params["block"].as<double>() : 0.0;
    if (!(block > 0.0)) {
      why = where + ": tiled runs need seeds that do not depend on the rest of the cloud: type fps with block > 0";
      return -1.0;
    }
    if (st.sampling.params["count"].as<int>() > 0) {
      why = where + ".block: blocks need coverage mode (sampling.count: 0), not a fixed count";
      return -1.0;
    }
    if (st.similarity.common.preselect > 0 && st.similarity.common.max_group > 1 &&
        st.similarity.common.descriptor_scale != "window") {
      why = "phase" + std::to_string(k + 1) +
            ".similarity.descriptor_scale: `cloud` standardises over the whole cloud; tiled runs need `window`";
      return -1.0;
    }
    const double r0 = std::max(st.patch.radius * (st.patch.radius_units == "spacing" ? s : 1.0),
                               st.patch.sparse == "grow" ? disc(st.patch.min_points) : 0.0);
    const double window = disc(st.similarity.common.window);
    const double surface = disc(32);  // the quadric fits of the matcher's surface model around each point
    const double seed_to_point = window + r0;  // a group's estimates reach this far from its seed
    // What a group reads around its seed (patches in its window and their surface fits), and what the
    // seeds of its block read (its points and r0 around them).
    const double reads = std::max(window + r0 + surface, block * r0 * std::sqrt(3.0) + r0);
    // Positions move between stages (by less than r0 + 5σ: farther estimates are dropped), while tiles
    // are cut on the input's.
    reach += seed_to_point + reads + r0 + 5.0 * ctx.sigma;
  }
  return reach;
}

Points CollaborativeDenoiser::run(const Cloud& noisy, const RunContext& ctx, double spacing) const {
  Points pilot;
  {
    if (ctx.on_progress) ctx.on_progress("pilot", 0, 0);
    StageTimer timer(ctx.summary, "pilot");
    RunSummary pilot_summary;  // the pilot's own figures, kept apart from this run's
    RunContext pilot_ctx = ctx;
    pilot_ctx.spacing = spacing;  // what the pilot would measure on `noisy`, or a tiled run's whole-cloud figure
    pilot_ctx.subset_spacing = 0.0, pilot_ctx.cloud_points = 0;  // this run's, not the pilot's
    pilot_ctx.summary = ctx.summary ? &pilot_summary : nullptr;
    const auto denoiser = params_.pilot.make();
    if (!denoiser->keeps_points())
      throw ConfigError("pilot.type: '" + params_.pilot.type + "' drops or resamples points and cannot be a pilot");
    pilot_ctx.on_stage = nullptr;  // the pilot's own intermediates are not this run's stages
    pilot = denoiser->denoise(noisy, pilot_ctx);
    if (ctx.summary) ctx.summary->merge(pilot_summary, "pilot.");
  }
  if (ctx.on_stage) ctx.on_stage("pilot", pilot);
  const PhaseData one{pilot, noisy.points, nullptr, ctx.sigma, spacing};
  Points phase1 = Phase(params_.phases[0], one, 0, ctx).run();
  if (params_.pipeline.phases == 1) return project_strays(std::move(phase1), ctx);
  if (ctx.on_stage) ctx.on_stage("phase1", phase1);
  // Phase II: groups, transforms and basis on the phase-I output, which is also the Wiener oracle.
  // Each further pass (beyond the paper) does the same on the previous pass's output; the coordinates
  // filtered are always the noisy ones. On fandisk the gain is the regrouping and the basis on a cleaner
  // guide: with phase I's output kept as eq. (10)'s oracle the second pass does as well (σ = 0.02, three
  // seeds: MSE −2.7% against −2.9%). Where a model's detail is finer than the first pass keeps, the
  // cleaner guide loses it (2% noise: blade +12%, bull +4%), so one pass is the default.
  Points guide = std::move(phase1);
  for (int pass = 1;; ++pass) {
    const PhaseData two{guide, noisy.points, &guide, ctx.sigma, spacing};
    Points out = Phase(params_.phases[1], two, 1, ctx, pass).run();
    if (pass == params_.pipeline.phase2_passes) return project_strays(std::move(out), ctx);
    if (ctx.on_stage) ctx.on_stage("phase2_pass" + std::to_string(pass), out);
    guide = std::move(out);
  }
}

Points CollaborativeDenoiser::project_strays(Points out, const RunContext& ctx) const {
  if (!(params_.pipeline.outliers > 0.0)) return out;
  StageTimer timer(ctx.summary, "outliers");
  const std::size_t moved = project_outliers(out, ctx.sigma, params_.pipeline.outliers, kProjectionPoints, ctx.threads);
  if (ctx.summary) ctx.summary->set("outliers_projected", static_cast<long long>(moved));
  return out;
}

void CollaborativeDenoiser::register_denoiser() {
  Registry<Denoiser>::Entry e;
  e.name = "pcsd";
  e.summary = "patch-collaborative spectral denoising (Algorithm 1): pilot, phase I, phase II";
  e.resolve = [](const config::Section& s, const std::vector<const char*>& extra) {
    return CollaborativeParams::parse(s, extra).to_yaml();
  };
  e.create = [](const config::Section& s) -> std::unique_ptr<Denoiser> {
    return std::make_unique<CollaborativeDenoiser>(CollaborativeParams::parse(s));
  };
  e.params = [] {
    std::vector<config::FieldDoc> rows;
    for (const auto& r : config::describe(PipelineSettings{})) rows.push_back({"pipeline." + r.key, r.value, r.doc, r.constraint});
    for (const auto& r : config::describe(PatchSettings{})) rows.push_back({"patch." + r.key, r.value, r.doc, r.constraint});
    for (const auto& r : config::describe(GroupSettings{})) rows.push_back({"similarity." + r.key, r.value, r.doc, r.constraint});
    for (const auto& r : config::describe(SpectralSettings{})) rows.push_back({"laplacian." + r.key, r.value, r.doc, r.constraint});
    return rows;
  };
  registry<Denoiser>().add(std::move(e));
}

}  // namespace pcsd
