#pragma once
/// Synthetic corruption of clean clouds, for experiments (paper, Section 3). Deterministic for a seed.
#include "pcsd/core/types.hpp"

#include <cstdint>

namespace pcsd {

/// i.i.d. Gaussian noise of std `sigma` (absolute units) added to each coordinate.
Points add_gaussian_noise(const Points& clean, double sigma, std::uint64_t seed);

/// Gaussian noise, then a `fraction` of the points (chosen at random) replaced by points uniformly
/// distributed in the cloud's bounding box grown by 10% on each side.
Points add_outliers(const Points& clean, double sigma, double fraction, std::uint64_t seed);

/// Scanner-like noise: std `sigma` along the (unit) view direction, `lateral` × sigma across it.
Points add_view_noise(const Points& clean, double sigma, const Vec3& view, double lateral, std::uint64_t seed);

}  // namespace pcsd
