// The plug-in path: stages defined and registered in test code only, chosen by YAML name.
#include "pcsd/pipeline/builtins.hpp"
#include "pcsd/pipeline/run_config.hpp"
#include "support/plugins.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

using namespace pcsd;

TEST_CASE("a Laplacian registered from outside the library runs in the pipeline by its YAML name", "[pipeline][plugin]") {
  register_builtins();
  test::register_test_plugins();
  const Points clean = test::sphere(1500, 1.0, 11);
  const Points noisy = test::noisy(clean, 0.02, 12);
  const long before = test::RandomWalkLaplacian::calls;
  const RunConfig c = RunConfig::load("", {"noise.sigma=0.02", "laplacian.type=random_walk", "laplacian.k=8",
                                           "similarity.window=30", "laplacian.eigenvectors=20"});
  CHECK(c.to_yaml()["laplacian"]["type"].as<std::string>() == "random_walk");
  const Points out = denoise(c, Cloud{noisy, {}}, 2, nullptr);
  CHECK(test::RandomWalkLaplacian::calls > before);
  double e_in = 0, e_out = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    e_in += std::pow(noisy[i].norm() - 1, 2);
    e_out += std::pow(out[i].norm() - 1, 2);
  }
  CHECK(e_out * 3 < e_in);
  CHECK_THROWS_WITH(RunConfig::load("", {"laplacian.type=random_walk", "laplacian.k=0"}), Catch::Contains("laplacian.k"));
}

TEST_CASE("estimates that move a point implausibly far are dropped one by one and counted and never emitted", "[pipeline][plugin]") {
  register_builtins();
  test::register_test_plugins();
  const Points noisy = test::noisy(test::sphere(1500, 1.0, 11), 0.02, 12);
  // Every group through the spectral estimator (the linear boundary one does not shrink anything), and
  // no SURE blend, which would pull the wild estimates back to the noisy points before the check sees them.
  const std::vector<std::string> base{"noise.sigma=0.02", "pipeline.phases=1", "similarity.window=30",
                                      "laplacian.eigenvectors=20", "boundary.estimator=spectral",
                                      "estimate.blend=none"};
  auto run = [&](const std::string& factor, RunSummary& summary, Points& pilot) {
    std::vector<std::string> set = base;
    set.push_back("phase1.shrinkage={type: scale, factor: " + factor + "}");
    return denoise(RunConfig::load("", set), Cloud{noisy, {}}, 2, &summary, [&](const std::string& stage, const Points& p) {
      if (stage == "pilot") pilot = p;
    });
  };
  RunSummary sound, broken;
  Points pilot, pilot2;
  const Points kept = run("1", sound, pilot);
  CHECK(std::get<long long>(*sound.find("phase1.dropped_estimates")) == 0);
  CHECK(kept != pilot);
  // Every estimate is thrown far off: all are dropped, no group fails, and every point keeps its pilot value.
  const Points out = run("1e6", broken, pilot2);
  CHECK(std::get<long long>(*broken.find("phase1.dropped_estimates")) > 1500);
  CHECK(std::get<long long>(*broken.find("phase1.failed_groups")) == 0);
  CHECK(std::get<long long>(*broken.find("phase1.points_without_estimate")) == 1500);
  CHECK(out == pilot2);
}
