#pragma once
/// Small geometric helpers used by several stages.
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/types.hpp"

#include <vector>

namespace pcsd {

/// The point spacing: the median over points of √(surface area per point), estimated from the radius r
/// of the k = 12 nearest distinct neighbours as r·√(π/k) (duplicates are skipped). Unlike the
/// nearest-neighbour distance it does not depend on how regular the sampling is, so a radius of c
/// spacings holds ≈ πc² points on a regular mesh and on a random sampling alike. 0 when every point
/// coincides. This is the unit of "multiple of the point spacing" settings.
double median_spacing(const Points& points, const KdTree& tree, int threads);

/// Principal frame of a point set: centroid and axes sorted by decreasing variance, so axes.col(2) is the
/// normal of the best-fit plane. eigenvalues are the (weighted) variances along those axes.
struct Frame {
  Vec3 centroid = Vec3::Zero();
  Mat3 axes = Mat3::Identity();  ///< right-handed: col(2) = col(0) × col(1)
  Vec3 eigenvalues = Vec3::Zero();
};

/// PCA of the points selected by `indices` (all points when indices is empty), optionally weighted.
Frame principal_frame(const Points& points, const std::vector<Index>& indices = {},
                      const std::vector<double>& weights = {});

/// The median of a vector (copied, not reordered in place). Empty → 0.
double median(std::vector<double> values);

/// Keeps `output` plausible against the `input` it came from: a point that is not finite or lies outside
/// `box` grown by `margin` on every side is replaced by input[i] (when `one_per_input`: output[i] belongs
/// to input[i]) or else removed. Returns how many points were replaced or removed.
std::size_t restore_implausible(Points& output, const Points& input, const BoundingBox& box, double margin,
                                bool one_per_input);

}  // namespace pcsd
