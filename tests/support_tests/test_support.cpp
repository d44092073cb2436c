#include "pcsd/core/random.hpp"
#include "pcsd/support/forward_search.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

using namespace pcsd;

TEST_CASE("forward search keeps the centre's side of a crease", "[support]") {
  // A roof: z = 0.6·|x − 0.25|, noisy; the centre sits on the left plane.
  Rng rng(3);
  Eigen::Matrix3Xd p(3, 600);
  for (int i = 0; i < 600; ++i) {
    const double x = 2 * rng.uniform() - 1, y = 2 * rng.uniform() - 1;
    p.col(i) = Eigen::Vector3d(x, y, 0.6 * std::abs(x - 0.25) + 0.01 * rng.normal());
  }
  p.col(0) = Eigen::Vector3d(-0.3, 0.0, 0.6 * 0.55);
  for (const char* on : {"signal", "guide"}) {
    ForwardSearch::Params params;
    params.on = on;
    const auto keep = ForwardSearch(params).select(p, p, 0, 0.01);
    std::size_t left = 0, right = 0, left_kept = 0, right_kept = 0;
    for (int i = 0; i < 600; ++i) {
      const bool kept = std::binary_search(keep.begin(), keep.end(), Eigen::Index(i));
      // Points clearly on either side (a band around the crease may go either way).
      if (p(0, i) < 0.15) ++left, left_kept += kept;
      if (p(0, i) > 0.35) ++right, right_kept += kept;
    }
    INFO(on << ": left " << left_kept << "/" << left << ", right " << right_kept << "/" << right);
    // With σ given the threshold is exact; from the guide its scale is LMedS on a few points (a bit low).
    CHECK(left_kept > (std::string(on) == "signal" ? 0.9 : 0.85) * left);
    CHECK(right_kept < 0.1 * right);
  }
}
