#pragma once
/// Aggregation: the weight of each estimate of a point by a collaborative group (Section 2.2,
/// "Averaging estimators"); the pipeline averages every point's estimates with these weights.
namespace pcsd {

/// What is known about one estimate of one point.
struct EstimateInfo {
  double distance_to_centre = 0.0;  ///< ‖x_i − x_j‖, x_j the centre of the member patch (eq. 6)
  double patch_radius = 0.0;        ///< r0, absolute units
  double quality_normal = 1.0;      ///< eq. (7): ‖S(f)‖ / ‖f‖ of the group's normal coordinate function
  double quality_product = 1.0;     ///< eq. (7) multiplied over the three coordinate functions
  double noise_variance = 0.0;      ///< the group's normal-coordinate estimate: its noise variance per point,
                                    ///< Σ_k ‖φ_k‖² g_k² σ_k² / n (g_k the shrinkage gain, σ_k the coefficient
                                    ///< noise, n the support's size), as in BM3D's aggregation weight
  double density = 1.0;             ///< collaborative-patch points near the point (≥ 1)
  double member_distance = 0.0;     ///< eq. (1) distance of the member patch to the reference
  double sigma = 0.0;               ///< noise std, absolute units
  bool in_reference = true;         ///< the point belongs to the reference patch (not another member)
};

class Aggregation {
 public:
  static constexpr const char* stage_name = "aggregation";
  virtual ~Aggregation() = default;
  /// The weight (≥ 0) of one estimate.
  virtual double weight(const EstimateInfo& estimate) const = 0;
};

}  // namespace pcsd
