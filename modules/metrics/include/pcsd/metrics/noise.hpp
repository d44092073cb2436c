#pragma once
/// Synthetic corruption of clean clouds, for experiments (paper, Section 3).
#include "pcsd/core/types.hpp"

#include <cstdint>

namespace pcsd {

/// i.i.d. Gaussian noise of std `sigma` (absolute units) added to each coordinate; deterministic for a seed.
Points add_gaussian_noise(const Points& clean, double sigma, std::uint64_t seed);

}  // namespace pcsd
