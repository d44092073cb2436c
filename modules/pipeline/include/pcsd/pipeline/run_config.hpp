#pragma once
/// The root configuration of a run. YAML:
///   method:   the registered denoiser to run (default `pcsd`, the collaborative method)
///   seed:     seed of every random choice
///   noise:    {sigma: number | auto, check: pilot | none}
///   pipeline, pilot, sampling, patch, similarity, laplacian, aggregation, phase1, phase2:
///             the collaborative method's sections (see collaborative.hpp)
///   <name>:   parameters of the baseline registered as <name> (e.g. `mls:`)
/// Unknown keys anywhere are errors naming the key path.
#include "pcsd/core/config.hpp"
#include "pcsd/core/denoiser.hpp"
#include "pcsd/pipeline/tiled.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcsd {

struct NoiseSettings {
  config::AutoNumber sigma;  ///< absolute noise std, or automatic
  std::string check = "pilot";
  std::string bound = "quiet";
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("sigma", sigma, "noise std in model units, or `auto` (estimated from the data)", positive());
    v("check", check,
      "with sigma: auto. `pilot`: where the MLS pilot's residuals at the estimate are flatter than a Gaussian "
      "(its fits span two sheets), lower the estimate until they are not (sigma_check.hpp); `none`: keep it",
      one_of({"pilot", "none"}));
    v("bound", bound,
      "with sigma: auto. `quiet`: below 0.2 point spacings, the estimate is at most 1.5× the residual scale "
      "of the cloud's quietest parts (i.i.d. noise is the same everywhere, a coarse model's misfit is not; "
      "a scanner's noise may not be); `none`: the whole cloud's scale",
      one_of({"quiet", "none"}));
  }
};

struct RunConfig {
  std::string method = "pcsd";
  std::uint64_t seed = 0;
  NoiseSettings noise;
  YAML::Node method_params;  ///< resolved parameters of `method` (for pcsd: its sections)

  /// Loads a file (empty: defaults only), applies `--set` assignments, validates everything.
  static RunConfig load(const std::string& file, const std::vector<std::string>& assignments = {});
  static RunConfig resolve(const config::Section& root);
  /// The resolved configuration (every default filled in) as YAML.
  YAML::Node to_yaml() const;
  std::unique_ptr<Denoiser> make_denoiser() const;
};

/// Runs the configured method: σ from the config or, for `auto`, estimated from the cloud (recorded in
/// the summary). The method runs on the cloud moved to its bounding-box centre; every point it returns
/// is finite and inside the input's bounding box grown by 5% of its largest side (+3σ), or else replaced by
/// its input point and counted (`points_restored`). `on_stage` receives the method's intermediate estimates,
/// `on_progress` its progress (see RunContext). With `tiles.size` > 0 the method runs tile by tile
/// (denoise_tiled; intermediate estimates are then not reported); with `tiles.spill` also set, the cloud waits
/// in a temporary file in that folder while the tiles run, so that only the tile being run is in memory.
Points denoise(const RunConfig& config, Cloud cloud, int threads, RunSummary* summary,
               std::function<void(const std::string&, const Points&)> on_stage = {},
               std::function<void(const std::string&, std::size_t, std::size_t)> on_progress = {},
               const TileSettings& tiles = {});

/// denoise() in two pieces, for a run whose tiles are shared among processes (apps/mpi.cpp), or a caller
/// that hands over its cloud instead of keeping a copy. prepare_run moves the cloud to its box centre,
/// merges repeated points (one measurement listed twice: closer than 10⁻³ of the cloud's scale), sets
/// σ (estimating it for `auto`, with the spacing) and makes the method; finish_run takes the method's
/// output on the centred cloud, restores implausible points, gives every repeat its point's output,
/// records `points_restored` (or `points_dropped`) and `points_out`, and moves the points back.
struct PreparedRun {
  Cloud centred;       ///< the input's distinct points, in the order they first appear, centred
  std::shared_ptr<const std::vector<Index>> repeats;  ///< input point → its point in `centred`; null if none repeat
  Vec3 centre = Vec3::Zero();
  BoundingBox box;     ///< the input's
  RunContext context;  ///< threads, seed, σ, the summary and callbacks (on_stage gets uncentred points)
  std::unique_ptr<Denoiser> denoiser;
};
PreparedRun prepare_run(const RunConfig& config, Cloud cloud, int threads, RunSummary* summary,
                        std::function<void(const std::string&, const Points&)> on_stage = {},
                        std::function<void(const std::string&, std::size_t, std::size_t)> on_progress = {});
/// `spilled`: the run's cloud, when it was moved to a file (its points then come from there).
Points finish_run(const PreparedRun& run, Points out, const SpilledCloud* spilled = nullptr);

}  // namespace pcsd
