#pragma once
/// The root configuration of a run. YAML sections:
///   method:   the registered denoiser to run
///   seed:     seed of every random choice
///   noise:    {sigma: number | auto}
///   pipeline: the collaborative pipeline's own settings (phases)
///   pilot:    the initial estimate of Algorithm 1, step 1: {type: <registered denoiser>, params…}
///   <name>:   parameters of the denoiser registered as <name> (e.g. `mls:`)
/// Unknown keys anywhere are errors naming the key path.
#include "pcsd/core/config.hpp"
#include "pcsd/core/denoiser.hpp"
#include "pcsd/core/registry.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcsd {

struct NoiseSettings {
  config::AutoNumber sigma;  ///< absolute noise std, or automatic
  template <class V>
  void visit(V& v) {
    v("sigma", sigma, "noise std in model units, or `auto` (estimated from the data)", config::positive());
  }
};

struct PipelineSettings {
  int phases = 2;
  template <class V>
  void visit(V& v) {
    v("phases", phases, "1: phase I (hard thresholding) only; 2: phase I then phase II (Wiener)", config::between(1, 2));
  }
};

struct RunConfig {
  std::string method = "mls";
  std::uint64_t seed = 0;
  NoiseSettings noise;
  PipelineSettings pipeline;
  StageSpec<Denoiser> pilot{"mls"};
  YAML::Node method_params;  ///< resolved parameters of `method`

  /// Loads a file (empty: defaults only), applies `--set` assignments, validates everything.
  static RunConfig load(const std::string& file, const std::vector<std::string>& assignments = {});
  /// Validates a root section.
  static RunConfig resolve(const config::Section& root);
  /// The resolved configuration (every default filled in) as YAML.
  YAML::Node to_yaml() const;
  std::unique_ptr<Denoiser> make_denoiser() const;
  /// The context of a run: seed, and sigma when it is given as a number.
  RunContext context(int threads, RunSummary* summary) const;
};

}  // namespace pcsd
