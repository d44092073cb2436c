#include "pcsd/pipeline/run_config.hpp"

#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/local_fit.hpp"
#include "pcsd/core/parallel.hpp"
#include "pcsd/core/registry.hpp"
#include "pcsd/pipeline/builtins.hpp"
#include "pcsd/pipeline/sigma_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pcsd {
namespace {
constexpr const char* kCollaborative = "pcsd";

/// A cloud that lists a point more than once (two exports concatenated, a mesh's seam vertices written
/// per face, a scan saved again at lower precision and appended) holds one measurement several times.
/// Run as given, each copy is the other's nearest neighbour: the σ estimate's leave-one-out fits pass
/// through the copy left in, and every patch holds the point twice. Fandisk at σ = 0.01 listed twice read
/// σ̂ = 0.45σ and came back at 0.81× its input's MSE, against 0.12× listed once; listed again with six
/// decimals it read σ̂ = 1.3·10⁻⁴σ, and the run left the cloud as it was. So points closer than kRepeat
/// of the cloud's typical distance to its kRepeatRank-th nearest point are one point, at its first place.
/// Six decimals move fandisk's points by at most 9·10⁻⁷, 3·10⁻⁵ of that scale. Two distinct points
/// that close (one in 10⁵ on a surface) move by a thousandth of a spacing when merged. The scale is a
/// median over the cloud, and the rank is above the copies' count, so that neither the copies themselves,
/// nor a far outlier, nor parts far apart move it (a bounding box would: two small clusters 10⁴ apart
/// merged 95% of their points at 10⁻⁶ of the box).
constexpr double kRepeat = 1e-3;
constexpr std::size_t kRepeatRank = 8;

double repeat_scale(const Points& p, const KdTree& tree, int threads) {
  constexpr std::size_t kSamples = 10000;
  const std::size_t stride = std::max<std::size_t>(1, p.size() / kSamples);
  std::vector<double> d((p.size() + stride - 1) / stride, 0.0);
  parallel_for(
      d.size(), threads,
      [&](std::size_t s) {
        std::vector<Neighbor> nn;
        tree.knn(p[s * stride], kRepeatRank + 1, nn);  // the point itself is the first
        d[s] = nn.empty() ? 0.0 : std::sqrt(nn.back().dist2);
      },
      256);
  return median(std::move(d));
}

/// `tree` is the cloud's; when this returns a map, the cloud has changed under it.
std::shared_ptr<const std::vector<Index>> merge_repeats(Cloud& cloud, const KdTree& tree, double tolerance, int threads) {
  const Points& p = cloud.points;
  if (p.size() < 2) return nullptr;
  std::vector<Index> first(p.size());  // the point each one is merged into (itself if none)
  std::iota(first.begin(), first.end(), Index{0});
  {
    std::vector<unsigned char> repeated(p.size(), 0);
    parallel_for(p.size(), threads, [&](std::size_t i) { repeated[i] = tree.count(p[i], tolerance) > 1; }, 1024);
    if (std::find(repeated.begin(), repeated.end(), 1) == repeated.end()) return nullptr;
    // In index order, so that the result is the same whatever the thread count: a point not merged yet
    // takes every later one within the tolerance that is not merged yet.
    std::vector<Neighbor> near;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!repeated[i] || first[i] != i) continue;
      tree.radius(p[i], tolerance, near);
      for (const Neighbor& n : near)
        if (n.index > i && first[n.index] == n.index) first[n.index] = static_cast<Index>(i);
    }
  }
  auto where = std::make_shared<std::vector<Index>>(p.size());
  Cloud distinct;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (first[i] != i) {
      (*where)[i] = (*where)[first[i]];  // first[i] < i: placed already
      continue;
    }
    (*where)[i] = static_cast<Index>(distinct.points.size());
    distinct.points.push_back(p[i]);
    if (cloud.has_normals()) distinct.normals.push_back(cloud.normals[i]);
  }
  cloud = std::move(distinct);
  return where;
}

Points expand_repeats(const std::vector<Index>& where, const Points& distinct) {
  Points out(where.size());
  for (std::size_t i = 0; i < where.size(); ++i) out[i] = distinct[where[i]];
  return out;
}
}  // namespace

RunConfig RunConfig::load(const std::string& file, const std::vector<std::string>& assignments) {
  return resolve(config::load(file, assignments));
}

RunConfig RunConfig::resolve(const config::Section& root) {
  register_builtins();
  const auto& denoisers = registry<Denoiser>();
  RunConfig c;
  config::Reader r(root);
  r("method", c.method, "registered denoiser to run");
  r("seed", c.seed, "seed of every random choice of the run");
  r("noise", c.noise, "noise model");
  if (!denoisers.contains(c.method)) root.fail("method", denoisers.unknown(c.method));
  // The root holds the collaborative method's sections and one section per baseline; every section
  // present is validated, selected or not, so a typo never goes unnoticed.
  std::vector<std::string> root_keys{"method", "seed", "noise"};
  for (const std::string& name : denoisers.names()) {
    if (name == kCollaborative) continue;
    root_keys.push_back(name);
    const config::Section s = root.child(name);
    if (s.node.IsDefined() || name == c.method) {
      YAML::Node resolved = denoisers.entry(name).resolve(s, {});
      if (name == c.method) c.method_params = resolved;
    }
  }
  std::vector<const char*> extra;
  for (const auto& k : root_keys) extra.push_back(k.c_str());
  YAML::Node collaborative = denoisers.entry(kCollaborative).resolve(root, extra);  // also the unknown-key check
  if (c.method == kCollaborative) c.method_params = collaborative;
  return c;
}

YAML::Node RunConfig::to_yaml() const {
  YAML::Node n(YAML::NodeType::Map);
  n["method"] = method;
  n["seed"] = config::Codec<std::uint64_t>::write(seed);
  n["noise"] = config::to_yaml(noise);
  if (method == kCollaborative) {
    for (const auto& kv : method_params) n[kv.first.Scalar()] = kv.second;
  } else {
    n[method] = method_params;
  }
  return n;
}

std::unique_ptr<Denoiser> RunConfig::make_denoiser() const {
  return registry<Denoiser>().create(method, method_params, method == kCollaborative ? "" : method);
}

PreparedRun prepare_run(const RunConfig& config, Cloud cloud, int threads, RunSummary* summary,
                        std::function<void(const std::string&, const Points&)> on_stage,
                        std::function<void(const std::string&, std::size_t, std::size_t)> on_progress) {
  // Every method runs on the cloud moved to its bounding-box centre: a scan in survey coordinates
  // (10⁶ units from the origin) would otherwise lose most of its digits in second-moment sums, and the
  // result would depend on where the cloud happens to sit.
  PreparedRun run;
  run.box = BoundingBox::of(cloud.points);
  run.centre = run.box.empty() ? Vec3::Zero() : Vec3(0.5 * (run.box.min + run.box.max));
  run.centred = std::move(cloud);
  for (Vec3& p : run.centred.points) p -= run.centre;
  const std::size_t points_in = run.centred.size();
  std::unique_ptr<KdTree> tree;  // the centred cloud's, kept for the σ estimate if the merge leaves it as it is
  {
    StageTimer timer(summary, "repeats");
    tree = std::make_unique<KdTree>(run.centred.points);
    // At least 10⁻¹⁵⁰ (its square still positive): the tree keeps only points strictly inside the radius,
    // and the scale of a cloud whose points are all repeated kRepeatRank times or more is 0.
    const double tolerance = std::max(kRepeat * repeat_scale(run.centred.points, *tree, threads), 1e-150);
    run.repeats = merge_repeats(run.centred, *tree, tolerance, threads);
    if (run.repeats || !config.noise.sigma.automatic) tree.reset();
  }
  if (summary) summary->set("points_repeated", static_cast<long long>(points_in - run.centred.size()));

  RunContext& ctx = run.context;
  if (on_stage)
    ctx.on_stage = [on_stage = std::move(on_stage), centre = run.centre, repeats = run.repeats,
                    distinct = run.centred.size()](const std::string& stage, Points estimate) {
      for (Vec3& p : estimate) p += centre;
      on_stage(stage, repeats && estimate.size() == distinct ? expand_repeats(*repeats, estimate) : estimate);
    };
  ctx.on_progress = std::move(on_progress);
  ctx.threads = threads;
  ctx.seed = config.seed;
  ctx.summary = summary;
  run.denoiser = config.make_denoiser();
  if (config.noise.sigma.automatic) {
    if (ctx.on_progress) ctx.on_progress("noise estimate", 0, 0);
    StageTimer timer(summary, "sigma_estimate");
    if (!tree) tree = std::make_unique<KdTree>(run.centred.points);
    // The estimator starts from the spacing, which the method (or a tiled run's plan) needs too: measured
    // once and handed on (at 10⁷ points the pass took 168 s on one thread).
    ctx.spacing = median_spacing(run.centred.points, *tree, threads);
    ctx.sigma = estimate_noise_sigma(run.centred.points, *tree, threads, kNoiseSamples, ctx.spacing,
                                     config.noise.bound == "quiet");
    const double estimated = ctx.sigma;
    if (config.noise.check == "pilot" && run.denoiser->uses_sigma())
      ctx.sigma = check_sigma(run.centred.points, *tree, ctx.spacing, ctx.sigma, threads, summary);
    if (summary)
      summary->set("sigma", ctx.sigma == estimated
                                ? fmt::format("{:.6g} (estimated)", ctx.sigma)
                                : fmt::format("{:.6g} (estimated {:.6g}, lowered by noise.check)", ctx.sigma, estimated));
  } else {
    ctx.sigma = config.noise.sigma.value;
    if (summary) summary->set("sigma", fmt::format("{:.6g} (given)", ctx.sigma));
  }
  tree.reset();  // before run.centred, which it refers to, moves out
  return run;
}

Points finish_run(const PreparedRun& run, Points out, const SpilledCloud* spilled) {
  const Denoiser& denoiser = *run.denoiser;
  const std::size_t inputs = spilled ? spilled->size() : run.centred.size();
  PCSD_CHECK(!denoiser.keeps_points() || out.size() == inputs, "a denoiser must return one point per input point");
  PCSD_CHECK(!spilled || denoiser.keeps_points(), "a spilled run keeps its points");
  // The last line of defence, whatever the method (a baseline may emit NaN or far-away points): a point
  // that is not finite or lies outside the input's box grown by kOutputMargin of its largest side (+3σ)
  // goes back to its input position, or is dropped by a method that does not keep points; either is counted.
  constexpr double kOutputMargin = 0.05;
  BoundingBox centred_box;
  if (!run.box.empty()) centred_box.min = run.box.min - run.centre, centred_box.max = run.box.max - run.centre;
  const double margin = kOutputMargin * run.box.largest_side() + 3.0 * run.context.sigma;
  std::size_t replaced = 0;
  if (!spilled) {
    replaced = restore_implausible(out, run.centred.points, centred_box, margin, denoiser.keeps_points());
  } else {
    // The input comes back from the file in pieces.
    constexpr std::size_t kPiece = std::size_t{1} << 16;
    Points piece;
    for (std::size_t begin = 0; begin < out.size(); begin += kPiece) {
      const std::size_t end = std::min(out.size(), begin + kPiece);
      piece.assign(out.begin() + static_cast<std::ptrdiff_t>(begin), out.begin() + static_cast<std::ptrdiff_t>(end));
      replaced += restore_implausible(piece, spilled->read(begin, end), centred_box, margin, true);
      std::copy(piece.begin(), piece.end(), out.begin() + static_cast<std::ptrdiff_t>(begin));
    }
  }
  // A method that keeps its points gives one per distinct point; each repeat gets its point's.
  if (run.repeats && denoiser.keeps_points()) out = expand_repeats(*run.repeats, out);
  if (RunSummary* summary = run.context.summary) {
    summary->set(denoiser.keeps_points() ? "points_restored" : "points_dropped", static_cast<long long>(replaced));
    summary->set("points_out", static_cast<long long>(out.size()));
  }
  for (Vec3& p : out) p += run.centre;
  return out;
}

Points denoise(const RunConfig& config, Cloud cloud, int threads, RunSummary* summary,
               std::function<void(const std::string&, const Points&)> on_stage,
               std::function<void(const std::string&, std::size_t, std::size_t)> on_progress, const TileSettings& tiles) {
  PreparedRun run = prepare_run(config, std::move(cloud), threads, summary, std::move(on_stage), std::move(on_progress));
  Points out;
  std::unique_ptr<SpilledCloud> spilled;
  {
    StageTimer timer(summary, "total");
    if (tiles.size > 0.0 && !tiles.spill.empty()) {
      // Streamed: once planned, the cloud waits on disk and each tile's points are read back for its run.
      const TilePlan plan = plan_tiles(*run.denoiser, run.centred, run.context, tiles);
      {
        StageTimer spill_timer(summary, "tiles.spill");
        spilled = std::make_unique<SpilledCloud>(run.centred, tiles.spill);
      }
      out.resize(run.centred.size());
      run.centred = Cloud{};
      run_tiles(*run.denoiser, plan.all, [&](const std::vector<Index>& members) { return spilled->gather(members); },
                run.context, out);
    } else {
      out = tiles.size > 0.0 ? denoise_tiled(*run.denoiser, run.centred, run.context, tiles)
                             : run.denoiser->denoise(run.centred, run.context);
    }
  }
  return finish_run(run, std::move(out), spilled.get());
}

}  // namespace pcsd
