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
};

}  // namespace pcsd
