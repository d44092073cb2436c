// The plug-in path: a Laplacian defined and registered in test code only, chosen by YAML name.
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
