#pragma once
/// Rotation-invariant shape descriptors of the patches P_i (radius r0 around each point), used to
/// pre-select candidates before the (costly) ICP of eq. (1).
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/types.hpp"

#include <array>
#include <vector>

namespace pcsd {

/// |H|·r0 and K·r0² (mean and Gaussian curvature of the patch's quadric fit, orientation-free), the PCA
/// eigenvalue ratios λ2/λ1 and λ3/λ1, and the fit's RMS residual / r0 (creases, corners). With
/// `standardise`, each is divided by its robust spread (median absolute deviation) over the cloud so that
/// the dimensions weigh alike; otherwise the caller scales them (window_scales).
using PatchDescriptor = std::array<double, 5>;

std::vector<PatchDescriptor> patch_descriptors(const Points& points, const KdTree& tree, double r0, int threads,
                                               bool standardise = true);

/// 1 / the median absolute deviation of each dimension over the descriptors of `window` (1 where it is 0):
/// the standardisation over a group's candidates rather than the whole cloud, which tiles cannot see.
PatchDescriptor window_scales(const std::vector<PatchDescriptor>& descriptors, const std::vector<Neighbor>& window);

inline double descriptor_distance2(const PatchDescriptor& a, const PatchDescriptor& b,
                                   const PatchDescriptor& scale = {1, 1, 1, 1, 1}) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d += (a[k] - b[k]) * (a[k] - b[k]) * scale[k] * scale[k];
  return d;
}

}  // namespace pcsd
