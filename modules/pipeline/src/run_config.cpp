#include "pcsd/pipeline/run_config.hpp"

#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/local_fit.hpp"
#include "pcsd/core/registry.hpp"
#include "pcsd/pipeline/builtins.hpp"

#include <fmt/format.h>

namespace pcsd {
namespace {
constexpr const char* kCollaborative = "pcsd";
}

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

Points denoise(const RunConfig& config, const Cloud& cloud, int threads, RunSummary* summary,
               std::function<void(const std::string&, const Points&)> on_stage) {
  RunContext ctx;
  ctx.on_stage = std::move(on_stage);
  ctx.threads = threads;
  ctx.seed = config.seed;
  ctx.summary = summary;
  if (config.noise.sigma.automatic) {
    StageTimer timer(summary, "sigma_estimate");
    const KdTree tree(cloud.points);
    ctx.sigma = estimate_noise_sigma(cloud.points, tree, threads);
    if (summary) summary->set("sigma", fmt::format("{:.6g} (estimated)", ctx.sigma));
  } else {
    ctx.sigma = config.noise.sigma.value;
    if (summary) summary->set("sigma", fmt::format("{:.6g} (given)", ctx.sigma));
  }
  Points out;
  const auto denoiser = config.make_denoiser();
  {
    StageTimer timer(summary, "total");
    out = denoiser->denoise(cloud, ctx);
  }
  PCSD_CHECK(!denoiser->keeps_points() || out.size() == cloud.size(), "a denoiser must return one point per input point");
  for (const Vec3& p : out) PCSD_CHECK(p.allFinite(), "a denoiser returned a non-finite point");
  if (summary) summary->set("points_out", static_cast<long long>(out.size()));
  return out;
}

}  // namespace pcsd
