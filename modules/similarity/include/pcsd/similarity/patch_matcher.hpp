#pragma once
/// Patch similarity: rigid alignment of a candidate patch onto a reference patch, and the patch
/// distance of eq. (1) that the collaborative group (eq. 2) thresholds. Patches are index lists into one
/// cloud (the phase's guide geometry), so per-point surface quantities are computed once per phase.
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/types.hpp"

#include <limits>
#include <memory>
#include <vector>

namespace pcsd {

struct Alignment {
  RigidTransform transform;  ///< maps candidate points into the reference patch's place
  double distance = std::numeric_limits<double>::infinity();  ///< eq. (1): RMS residual, a length like σ
  bool converged = false;
  int iterations = 0;
};

class PatchMatcher {
 public:
  static constexpr const char* stage_name = "similarity";
  virtual ~PatchMatcher() = default;

  /// What the matcher computes once per cloud (normals, curvatures, …).
  class CloudModel {
   public:
    virtual ~CloudModel() = default;
  };
  /// What it computes once per reference patch (search tree, frame, …).
  class Reference {
   public:
    virtual ~Reference() = default;
  };

  /// `cloud` and `tree` outlive the model; sigma is the noise level in absolute units (0 = unknown).
  virtual std::unique_ptr<CloudModel> prepare_cloud(const Points& cloud, const KdTree& tree, double sigma,
                                                    int threads) const = 0;
  virtual std::unique_ptr<Reference> prepare(const CloudModel& model, const std::vector<Index>& reference) const = 0;
  /// Aligns the candidate onto the reference. A matcher may stop early, unconverged, once the distance
  /// is certainly above `give_up_above` (the caller's acceptance threshold μ).
  virtual Alignment align(const CloudModel& model, const Reference& reference, const std::vector<Index>& candidate,
                          double give_up_above) const = 0;
};

}  // namespace pcsd
