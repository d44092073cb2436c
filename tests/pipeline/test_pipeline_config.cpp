#include "pcsd/baselines/mls.hpp"
#include "pcsd/pipeline/run_config.hpp"
#include "support/files.hpp"

#include <filesystem>

#include <catch2/catch.hpp>

using namespace pcsd;
using Catch::Contains;

namespace {
RunConfig from(const std::string& yaml, std::vector<std::string> sets = {}) {
  YAML::Node root = yaml.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Load(yaml);
  auto src = std::make_shared<config::Source>();
  for (const auto& s : sets) config::apply_assignment(root, s, *src);
  return RunConfig::resolve(config::Section{root, "", src});
}
}  // namespace

TEST_CASE("the collaborative method is the default and its sections sit at the root", "[pipeline][config]") {
  const RunConfig c = from("");
  CHECK(c.method == "pcsd");
  const YAML::Node y = c.to_yaml();
  CHECK(y["pipeline"]["phases"].as<int>() == 2);
  CHECK(y["pilot"]["type"].as<std::string>() == "mls");
  CHECK(y["similarity"]["type"].as<std::string>() == "quadratic_distance");
  CHECK(y["similarity"]["max_group"].as<int>() == 16);
  CHECK(y["phase1"]["shrinkage"]["type"].as<std::string>() == "hard_threshold");
  CHECK(y["phase2"]["shrinkage"]["type"].as<std::string>() == "wiener");
}

TEST_CASE("the pilot defaults to the MLS on a ladder of radii; a written MLS pilot reads over that", "[pipeline][config]") {
  auto pilot = [](const std::string& yaml, std::vector<std::string> sets = {}) { return from(yaml, std::move(sets)).to_yaml()["pilot"]; };
  CHECK(pilot("")["scales"].as<int>() == 3);
  CHECK(pilot("pilot: mls")["scales"].as<int>() == 3);
  const YAML::Node plain = pilot("pilot: {type: mls, robust: 0}");
  CHECK(plain["scales"].as<int>() == 3);
  CHECK(plain["robust"].as<double>() == 0.0);
  CHECK(pilot("", {"pilot.scales=1"})["scales"].as<int>() == 1);
  // Another denoiser does not inherit MLS keys, and the MLS baseline keeps its own default (one radius).
  CHECK_FALSE(pilot("pilot: {type: bilateral}")["scales"]);
  CHECK(from("method: mls").to_yaml()["mls"]["scales"].as<int>() == 1);
  // A collaborative pilot's own pilot has the same default.
  CHECK(pilot("pilot: {type: pcsd}")["pilot"]["scales"].as<int>() == 3);
}

TEST_CASE("phase sections override shared ones key by key", "[pipeline][config]") {
  const RunConfig c = from("similarity: {window: 50, mu: 2}\nphase2: {similarity: {max_group: 1}}");
  const YAML::Node y = c.to_yaml();
  CHECK(y["similarity"]["window"].as<int>() == 50);
  CHECK_FALSE(y["phase1"]["similarity"]);  // phase I uses the shared section
  CHECK(y["phase2"]["similarity"]["max_group"].as<int>() == 1);
  CHECK(y["phase2"]["similarity"]["window"].as<int>() == 50);  // inherited
  CHECK(y["phase2"]["similarity"]["mu"].as<double>() == 2.0);
  // The printed config reads back to itself.
  const RunConfig again = RunConfig::resolve(config::Section{YAML::Load(config::emit(y)), ""});
  CHECK(config::emit(again.to_yaml()) == config::emit(y));
}

TEST_CASE("a phase's stage parameters stay in that phase", "[pipeline][config]") {
  // Stage parameters are YAML nodes; a phase's copy of the shared section must not write through to it.
  const RunConfig c = from("", {"phase1.sampling.coverage=1", "phase2.laplacian.k=7"});
  const YAML::Node y = c.to_yaml();
  CHECK(y["sampling"]["coverage"].as<int>() == 3);
  CHECK(y["phase1"]["sampling"]["coverage"].as<int>() == 1);
  CHECK_FALSE(y["phase2"]["sampling"]);
  CHECK(y["laplacian"]["k"].as<int>() == 10);
  CHECK(y["phase2"]["laplacian"]["k"].as<int>() == 7);
  CHECK_FALSE(y["phase1"]["laplacian"]);
}

TEST_CASE("pipeline config errors name the key path", "[pipeline][config]") {
  CHECK_THROWS_WITH(from("similarity: {max_grop: 4}"), Contains("similarity.max_grop") && Contains("did you mean 'max_group'"));
  CHECK_THROWS_WITH(from("", {"similarity.max_group=0"}), Contains("similarity.max_group (--set)") && Contains(">= 1"));
  CHECK_THROWS_WITH(from("", {"laplacian.type=cotan"}), Contains("laplacian.type") && Contains("registered: belkin, knn_graph"));
  CHECK_THROWS_WITH(from("", {"phase2.laplacian.k=0"}), Contains("phase2.laplacian.k"));
  CHECK_THROWS_WITH(from("phase1: {window: 3}"), Contains("phase1.window") && Contains("unknown key"));
  CHECK_THROWS_WITH(from("shrinkage: {type: wiener}"), Contains("shrinkage") && Contains("phase1"));
  CHECK_THROWS_WITH(from("", {"pipeline.phases=3"}), Contains("pipeline.phases") && Contains("in [1, 2]"));
  CHECK_THROWS_WITH(from("", {"pipeline.phase2_passes=0"}), Contains("pipeline.phase2_passes") && Contains("in [1, 8]"));
  CHECK_THROWS_WITH(from("", {"pilot.neighbourhood=knn"}), Contains("pilot.scales") && Contains("neighbourhood: radius"));
  CHECK_NOTHROW(from("", {"pilot.neighbourhood=knn", "pilot.scales=1"}));
  CHECK_THROWS_WITH(from("", {"patch.max_points=8"}), Contains("patch.max_points (--set)") && Contains("below min_points (16)"));
  CHECK_THROWS_WITH(from("", {"phase2.patch.max_points=8"}), Contains("phase2.patch.max_points"));
  CHECK_NOTHROW(from("", {"patch.max_points=16"}));
  CHECK_THROWS_WITH(from("", {"method=nope"}), Contains("method") && Contains("registered: ") && Contains(" mls,") && Contains("pcsd)"));
  // A baseline's section is validated even when another method is selected.
  CHECK_THROWS_WITH(from("mls: {radius: -1}"), Contains("mls.radius"));
  CHECK_THROWS_WITH(from("", {"pilot.type=pcsd", "pilot.pipeline.phases=9"}), Contains("pilot.pipeline.phases"));
}

TEST_CASE("every shipped config loads, and each ablation differs from the default in one section only", "[pipeline][config]") {
  const std::string configs = std::string(PCSD_SOURCE_DIR) + "/configs";
  const YAML::Node base = RunConfig::load(configs + "/default.yaml").to_yaml();
  for (const char* f : {"default.yaml", "paper.yaml", "mls.yaml"}) CHECK_NOTHROW(RunConfig::load(configs + "/" + f));
  std::size_t ablations = 0;
  for (const auto& entry : std::filesystem::directory_iterator(configs + "/ablations")) {
    INFO(entry.path());
    const YAML::Node y = RunConfig::load(entry.path().string()).to_yaml();
    std::vector<std::string> changed;
    for (const auto& kv : y)
      if (config::emit(kv.second) != config::emit(base[kv.first.Scalar()])) changed.push_back(kv.first.Scalar());
    CHECK(changed.size() == 1);
    ++ablations;
  }
  CHECK(ablations >= 8);
}

TEST_CASE("configs extend others: merged by section, a new type replaces, ~ removes, errors name the right file", "[config]") {
  test::TempDir dir;
  test::write_bytes(dir.file("base.yaml"), "mls:\n  radius: 3\n  order: 2\nsimilarity:\n  type: quadratic_distance\n  damping: 0.001\n  window: 50\n");
  test::write_bytes(dir.file("child.yaml"), "extends: base.yaml\nmls:\n  order: 1\nsimilarity:\n  type: ceres_point_to_plane\n");
  const YAML::Node y = RunConfig::load(dir.file("child.yaml"), {"method=mls"}).to_yaml();
  CHECK(y["mls"]["radius"].as<double>() == 3.0);
  CHECK(y["mls"]["order"].as<int>() == 1);
  const YAML::Node c = RunConfig::load(dir.file("child.yaml")).to_yaml();
  CHECK(c["similarity"]["type"].as<std::string>() == "ceres_point_to_plane");
  CHECK(c["similarity"]["window"].as<int>() == 200);  // replaced, not merged: the default again
  test::write_bytes(dir.file("drop.yaml"), "extends: base.yaml\nmls:\n  radius: ~\n");
  CHECK(RunConfig::load(dir.file("drop.yaml"), {"method=mls"}).to_yaml()["mls"]["radius"].as<double>() == MlsDenoiser::Params{}.radius);
  test::write_bytes(dir.file("bad_child.yaml"), "extends: base.yaml\n\nmls:\n  order: 7\n");
  CHECK_THROWS_WITH(RunConfig::load(dir.file("bad_child.yaml")), Contains("mls.order (" + dir.file("bad_child.yaml") + ":4)"));
  test::write_bytes(dir.file("bad_base.yaml"), "mls:\n  ordr: 1\n");
  test::write_bytes(dir.file("uses_bad.yaml"), "extends: bad_base.yaml\n");
  CHECK_THROWS_WITH(RunConfig::load(dir.file("uses_bad.yaml")), Contains("mls.ordr (" + dir.file("bad_base.yaml") + ":2)"));
  test::write_bytes(dir.file("loop.yaml"), "extends: loop.yaml\n");
  CHECK_THROWS_WITH(RunConfig::load(dir.file("loop.yaml")), Contains("too deep"));
  test::write_bytes(dir.file("gone.yaml"), "extends: missing.yaml\n");
  CHECK_THROWS_WITH(RunConfig::load(dir.file("gone.yaml")), Contains("missing.yaml") && Contains("cannot open"));
}
