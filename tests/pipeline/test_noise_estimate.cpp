#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/local_fit.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

using namespace pcsd;

TEST_CASE("the noise estimate is within 20% on a sphere, a cube and a plane, from nearly clean (σ = 0.1% of the size) to 2%", "[noise]") {
  for (int shape = 0; shape < 3; ++shape)
    for (double sigma : {0.001, 0.0025, 0.005, 0.01, 0.02}) {
      const Points clean = shape == 0 ? test::sphere(8000, 0.5, 1) : shape == 1 ? test::cube(8000, 1.0, 1) : test::plane(8000, 1.0, 1);
      const Points noisy = test::noisy(clean, sigma, 2);
      const KdTree tree(noisy);
      const double estimate = estimate_noise_sigma(noisy, tree, 2);
      INFO("shape " << shape << " sigma " << sigma << " estimate " << estimate);
      CHECK(estimate == Approx(sigma).epsilon(0.2));
    }
}
