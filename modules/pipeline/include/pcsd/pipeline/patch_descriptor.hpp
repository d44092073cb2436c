#pragma once
/// Rotation-invariant shape descriptors of the patches P_i (radius r0 around each point), used to
/// pre-select candidates before the (costly) ICP of eq. (1).
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/types.hpp"

#include <array>
#include <vector>

namespace pcsd {

/// |H|·r0 and K·r0² (mean and Gaussian curvature of the patch's quadric fit, orientation-free), the PCA
/// eigenvalue ratios λ2/λ1 and λ3/λ1, and the fit's RMS residual / r0 (creases, corners) — each divided
/// by its robust spread over the cloud so that the dimensions weigh alike.
using PatchDescriptor = std::array<double, 5>;

std::vector<PatchDescriptor> patch_descriptors(const Points& points, const KdTree& tree, double r0, int threads);

inline double descriptor_distance2(const PatchDescriptor& a, const PatchDescriptor& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d += (a[k] - b[k]) * (a[k] - b[k]);
  return d;
}

}  // namespace pcsd
