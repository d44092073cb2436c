#include "pcsd/pipeline/run_config.hpp"

#include "pcsd/core/registry.hpp"
#include "pcsd/pipeline/builtins.hpp"

namespace pcsd {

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
  r("pipeline", c.pipeline, "collaborative pipeline settings");
  r("pilot", c.pilot, "initial estimate (Algorithm 1, step 1)");
  // Each denoiser's parameters live in a section named after it; sections present are validated
  // even when another method is selected, so a typo never goes unnoticed.
  for (const std::string& name : denoisers.names()) {
    r.accept(name.c_str());
    const config::Section s = root.child(name);
    if (s.node.IsDefined() && name != c.method) denoisers.entry(name).resolve(s, {});
  }
  r.finish();
  if (!denoisers.contains(c.method)) root.fail("method", denoisers.unknown(c.method));
  c.method_params = denoisers.entry(c.method).resolve(root.child(c.method), {});
  return c;
}

YAML::Node RunConfig::to_yaml() const {
  YAML::Node n(YAML::NodeType::Map);
  n["method"] = method;
  n["seed"] = config::Codec<std::uint64_t>::write(seed);
  n["noise"] = config::to_yaml(noise);
  n["pipeline"] = config::to_yaml(pipeline);
  n["pilot"] = config::Codec<StageSpec<Denoiser>>::write(pilot);
  n[method] = method_params;
  return n;
}

std::unique_ptr<Denoiser> RunConfig::make_denoiser() const {
  return registry<Denoiser>().create(method, method_params, method);
}

RunContext RunConfig::context(int threads, RunSummary* summary) const {
  RunContext ctx;
  ctx.threads = threads;
  ctx.seed = seed;
  ctx.sigma = noise.sigma.automatic ? 0.0 : noise.sigma.value;
  ctx.summary = summary;
  return ctx;
}

}  // namespace pcsd
