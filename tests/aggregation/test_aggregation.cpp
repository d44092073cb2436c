#include "pcsd/aggregation/paper_weights.hpp"
#include "pcsd/aggregation/weighted_mean.hpp"
#include "pcsd/core/random.hpp"

#include <catch2/catch.hpp>

using namespace pcsd;

TEST_CASE("paper weights are non-negative and follow eqs. 6-7 and the density factor", "[aggregation]") {
  Rng rng(1);
  PaperWeights::Params paper;
  paper.quality = "normal";
  const PaperWeights w(paper);
  for (int i = 0; i < 1000; ++i) {
    EstimateInfo e;
    e.distance_to_centre = rng.uniform();
    e.patch_radius = 0.5 * rng.uniform();
    e.quality_normal = 2 * rng.uniform() - 0.5;
    e.quality_product = rng.uniform();
    e.density = 10 * rng.uniform();
    e.in_reference = rng.uniform() < 0.5;
    REQUIRE(w.weight(e) >= 0.0);
  }
  EstimateInfo e;
  e.distance_to_centre = 0.1;
  e.patch_radius = 0.2;
  e.quality_normal = 0.8;
  e.density = 4;
  CHECK(w.weight(e) == Approx(std::exp(-0.01 / 0.01) * 0.8 / 4));  // σ_D = 0.5 r0 = 0.1
  PaperWeights::Params ref_only = paper;
  ref_only.members = "reference";
  e.in_reference = false;
  CHECK(PaperWeights(ref_only).weight(e) == 0.0);
}

TEST_CASE("variance weights are BM3D's: σ² over the estimate's noise variance", "[aggregation]") {
  PaperWeights::Params p;
  p.quality = "variance";
  p.spatial = false;
  p.density = false;
  const PaperWeights w(p);
  EstimateInfo e;
  e.sigma = 0.1;
  e.noise_variance = 0.0025;  // e.g. 25 of 100 coefficients kept: σ²/4
  CHECK(w.weight(e) == Approx(4.0));
  e.noise_variance = 0.0;  // nothing kept: large but finite
  CHECK(std::isfinite(w.weight(e)));
  CHECK(w.weight(e) > 1e5);
}

TEST_CASE("the weighted mean normalises each point's weights", "[aggregation]") {
  WeightedMean m(3);
  m.add(0, Vec3(1, 0, 0), 1.0);
  m.add(0, Vec3(3, 0, 0), 3.0);
  m.add(1, Vec3(0, 5, 0), 0.2);
  std::size_t without = 0;
  const Points fallback{Vec3::Zero(), Vec3::Zero(), Vec3(7, 7, 7)};
  const Points r = m.result(fallback, &without);
  CHECK(r[0] == Vec3(2.5, 0, 0));  // (1·1 + 3·3) / 4
  CHECK(r[1] == Vec3(0, 5, 0));
  CHECK(r[2] == Vec3(7, 7, 7));
  CHECK(without == 1);
  CHECK(m.weight_sum()[0] == 4.0);
  CHECK(m.weight_sq_sum()[0] == 10.0);
  CHECK_THROWS_AS(m.add(2, Vec3::Zero(), -1.0), Error);
}
