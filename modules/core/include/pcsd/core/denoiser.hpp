#pragma once
/// A whole denoiser: noisy cloud in, one output point per input point out. The collaborative method,
/// the baselines and the pilot stage (Algorithm 1, step 1) are all Denoisers, chosen by registered name.
#include "pcsd/core/summary.hpp"
#include "pcsd/core/types.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace pcsd {

/// What a run needs besides the data: it never changes results except through seed and sigma.
struct RunContext {
  int threads = 1;           ///< worker threads (results do not depend on it)
  std::uint64_t seed = 0;    ///< seed of every random choice of the run
  double sigma = 0.0;        ///< noise std in absolute units if known (> 0); 0 = unknown
  /// Set for tiled runs (Denoiser::prepare_tiles), so that each tile uses the whole cloud's figures: its
  /// median point spacing, that of the subset a dense cloud runs on, and its size. 0 = measure the input.
  double spacing = 0.0;
  double subset_spacing = 0.0;
  std::size_t cloud_points = 0;
  RunSummary* summary = nullptr;  ///< where stages record figures (may be null)
  /// Called with each intermediate estimate a denoiser produces (the collaborative method: "pilot",
  /// "phase1"), so one run yields every stage's output for ablations; may be empty.
  std::function<void(const std::string& stage, const Points& estimate)> on_stage;
  /// Progress of a long stage: `done` of `total` work items (0 = not known yet), e.g. groups of a phase.
  /// Called from worker threads, possibly at once: it must be thread-safe and cheap. May be empty.
  std::function<void(const std::string& stage, std::size_t done, std::size_t total)> on_progress;
};

class Denoiser {
 public:
  static constexpr const char* stage_name = "denoiser";
  virtual ~Denoiser() = default;
  /// Returns finite points: exactly one per input point, in input order, when keeps_points().
  virtual Points denoise(const Cloud& noisy, const RunContext& context) const = 0;
  /// False for methods that drop or resample points (their output cannot serve as a pilot).
  virtual bool keeps_points() const { return true; }
  /// False for methods that never read context.sigma: an estimated σ is then not checked against the pilot
  /// (noise.check), whose projections would only add to their time.
  virtual bool uses_sigma() const { return true; }
  /// Tiled runs: measures on the whole cloud what denoise() would measure on its input (spacings; σ is
  /// already in `context`) and stores it in `context`, so that every tile runs with the same figures. Returns
  /// the reach: how far from a point the input can change that point's output, the halo a tile needs for
  /// its points to come out as in an untiled run. < 0, with `why` set, when the method cannot run tiled.
  virtual double prepare_tiles(const Cloud& cloud, RunContext& context, std::string& why) const {
    (void)cloud, (void)context;
    why = "this method has no bounded reach (only pcsd and mls run tiled)";
    return -1.0;
  }
};

}  // namespace pcsd
