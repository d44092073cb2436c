#include "pcsd/experiments/experiment.hpp"
#include "pcsd/core/denoiser.hpp"
#include "pcsd/core/registry.hpp"
#include "pcsd/pipeline/builtins.hpp"
#include "support/files.hpp"

#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace pcsd;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST_CASE("an experiment runs, tunes per level, reports, and resumes without redoing work", "[experiments]") {
  test::TempDir dir;
  const std::string spec = dir.file("exp.yaml");
  test::write_bytes(spec, "name: tiny\ndescription: harness test\nmodels:\n  - {mesh: " + test::data_file("meshes/elephant.off") +
                              "}\nnoise: {kinds: [gaussian], levels: [0.005, 0.01], units: relative}\nseeds: [1, 2]\n"
                              "methods:\n  - {name: mls, set: {method: mls}, grid: {mls.radius: [2.0, 4.5]}}\n"
                              "ablations:\n  base: " + std::string(PCSD_SOURCE_DIR) + "/configs/mls.yaml\n"
                              "  swaps:\n    - {name: order1, set: {mls.order: 1}, note: plane fits}\n"
                              "published:\n  - {name: \"book, made up\", values: {0.01: [1e-5, 2e-6]}}\n");
  experiments::ExperimentOptions options;
  options.output = dir.file("out");
  options.threads = 2;
  options.quiet = true;
  // noisy + mls default + 2 grid points + ablation base + 1 swap = 6 per case; 2 levels × 2 seeds.
  CHECK(experiments::run_experiment(spec, options) == 24);
  CHECK(experiments::run_experiment(spec, options) == 0);  // everything is cached
  const std::string csv = slurp(dir.file("out/results.csv"));
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 25);
  const std::string md = slurp(dir.file("out/results.md"));
  CHECK_THAT(md, Catch::Contains("## elephant — gaussian noise"));
  CHECK_THAT(md, Catch::Contains("| mls (tuned) |"));
  CHECK_THAT(md, Catch::Contains("| book, made up (published) |"));
  CHECK_THAT(md, Catch::Contains("chosen: σ=0.005 → `mls.radius="));
  CHECK_THAT(md, Catch::Contains("| order1 |"));
  // The note, then per level what the paired seeds showed.
  CHECK_THAT(md, Catch::Contains("| plane fits — σ=0.005: ") && Catch::Contains(" seeds"));
  CHECK(std::filesystem::exists(dir.file("out/summary.csv")));
  CHECK(std::filesystem::exists(dir.file("out/configs/mls.yaml")));
  CHECK(std::filesystem::exists(dir.file("out/outputs/elephant__gaussian__0.01__mls.txt")));
  if (std::filesystem::exists("/usr/bin/python3") && std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") == 0)
    CHECK(std::filesystem::exists(dir.file("out/mse_vs_sigma_elephant_gaussian.png")));
  // An interrupted run leaves a cut line: it is ignored and redone.
  {
    std::ofstream out(dir.file("out/results.csv"), std::ios::app);
    out << "elephant,gaussian,0.01,0.01";
  }
  std::filesystem::remove(dir.file("out/cache/elephant__gaussian__0.01__s2.ply"));
  CHECK(experiments::run_experiment(spec, options) == 0);
}

TEST_CASE("experiment files are checked strictly, configurations before anything runs", "[experiments]") {
  test::TempDir dir;
  experiments::ExperimentOptions options;
  options.output = dir.file("out");
  options.quiet = true;
  auto run = [&](const std::string& text) {
    test::write_bytes(dir.file("e.yaml"), text);
    experiments::run_experiment(dir.file("e.yaml"), options);
  };
  const std::string model = "models: [{mesh: " + test::data_file("meshes/elephant.off") + "}]\n";
  CHECK_THROWS_WITH(run(model + "nosie: {}\n"), Catch::Contains("nosie") && Catch::Contains("did you mean 'noise'"));
  CHECK_THROWS_WITH(run(model + "methods: [{name: x, set: {mls.radiuss: 2}}]\n"),
                    Catch::Contains("methods[0] (x)") && Catch::Contains("mls.radiuss"));
  CHECK_THROWS_WITH(run(model + "methods: [{name: x, grid: {mls.radius: 3}}]\n"), Catch::Contains("non-empty list"));
  CHECK_THROWS_WITH(run("models: [{mesh: a.off, cloud: b.ply}]\n"), Catch::Contains("exactly one of"));
  CHECK_THROWS_WITH(run(model + "noise: {kinds: [pink]}\n"), Catch::Contains("unknown noise kind 'pink'"));
  CHECK_FALSE(std::filesystem::exists(dir.file("out/results.csv")));
}

TEST_CASE("every shipped experiment file validates: its configs, sets and grids (--plan)", "[experiments]") {
  register_builtins();
  const std::vector<std::string> built = registry<Denoiser>().names();
  test::TempDir dir;
  experiments::ExperimentOptions options;
  options.output = dir.file("out");
  options.quiet = true;
  options.plan_only = true;
  std::size_t files = 0, checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(PCSD_SOURCE_DIR) + "/configs/experiments")) {
    INFO(entry.path());
    ++files;
    // The CGAL and PCL baselines are optional: a build without them cannot plan the files that use them.
    std::string missing;
    const YAML::Node methods = YAML::LoadFile(entry.path().string())["methods"];
    for (std::size_t i = 0; methods.IsSequence() && i < methods.size(); ++i)
      if (const YAML::Node set = methods[i]["set"]; set && set["method"] &&
          std::find(built.begin(), built.end(), set["method"].as<std::string>()) == built.end())
        missing = set["method"].as<std::string>();
    if (!missing.empty()) {
      WARN(entry.path().string() + ": not checked, this build has no '" + missing + "'");
      continue;
    }
    CHECK(experiments::run_experiment(entry.path().string(), options) == 0);
    ++checked;
  }
  CHECK(files >= 7);
  CHECK(checked >= 1);  // ablations.yaml uses no optional baseline
  CHECK_FALSE(std::filesystem::exists(dir.file("out")));  // a plan writes nothing
}
