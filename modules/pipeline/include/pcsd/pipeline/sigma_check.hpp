#pragma once
/// A check of an estimated σ against what the MLS pilot removes with it (`noise.check: pilot`).
#include "pcsd/core/denoiser.hpp"

namespace pcsd {

class KdTree;

/// σ̂, or a lower σ where the pilot's residuals at σ̂ are flatter than a Gaussian's: the sign of a fit that
/// spans two sheets (docs/results.md, "Where the pilot's residual says σ̂ is too large"). `tree` is built on
/// `points`; `summary`, if given, receives the residual's shape at σ̂ (`sigma_check.shape`) and, where σ is
/// lowered, σ̂ (`sigma_check.lowered_from`).
double check_sigma(const Points& points, const KdTree& tree, double spacing, double sigma, int threads,
                   RunSummary* summary);

}  // namespace pcsd
