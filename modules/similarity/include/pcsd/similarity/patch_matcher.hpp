#pragma once
/// Patch similarity: rigid alignment of a candidate patch onto a reference patch, and the patch
/// distance of eq. (1) that the collaborative group (eq. 2) thresholds.
#include "pcsd/core/types.hpp"

#include <memory>

namespace pcsd {

struct Alignment {
  RigidTransform transform;  ///< maps candidate points into the reference patch's frame
  double distance = 0.0;     ///< eq. (1): RMS residual after alignment, a length comparable to σ
  bool converged = false;
  int iterations = 0;
};

class PatchMatcher {
 public:
  static constexpr const char* stage_name = "similarity";
  virtual ~PatchMatcher() = default;

  /// Whatever the matcher precomputes once per reference patch (search tree, normals, curvatures).
  class Reference {
   public:
    virtual ~Reference() = default;
  };
  /// Prepares a reference patch (3 × n points); sigma is the noise level in absolute units (0 = unknown).
  virtual std::unique_ptr<Reference> prepare(const Eigen::Matrix3Xd& reference, double sigma) const = 0;
  /// Aligns a candidate patch onto a prepared reference, starting from `initial`.
  virtual Alignment align(const Reference& reference, const Eigen::Matrix3Xd& candidate,
                          const RigidTransform& initial) const = 0;
};

}  // namespace pcsd
