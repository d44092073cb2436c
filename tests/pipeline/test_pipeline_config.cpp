#include "pcsd/pipeline/run_config.hpp"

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

TEST_CASE("pipeline config errors name the key path", "[pipeline][config]") {
  CHECK_THROWS_WITH(from("similarity: {max_grop: 4}"), Contains("similarity.max_grop") && Contains("did you mean 'max_group'"));
  CHECK_THROWS_WITH(from("", {"similarity.max_group=0"}), Contains("similarity.max_group (--set)") && Contains(">= 1"));
  CHECK_THROWS_WITH(from("", {"laplacian.type=cotan"}), Contains("laplacian.type") && Contains("registered: knn_graph"));
  CHECK_THROWS_WITH(from("", {"phase2.laplacian.k=0"}), Contains("phase2.laplacian.k"));
  CHECK_THROWS_WITH(from("phase1: {window: 3}"), Contains("phase1.window") && Contains("unknown key"));
  CHECK_THROWS_WITH(from("shrinkage: {type: wiener}"), Contains("shrinkage") && Contains("phase1"));
  CHECK_THROWS_WITH(from("", {"pipeline.phases=3"}), Contains("pipeline.phases") && Contains("in [1, 2]"));
  CHECK_THROWS_WITH(from("", {"method=nope"}), Contains("method") && Contains("registered: mls, pcsd"));
  // A baseline's section is validated even when another method is selected.
  CHECK_THROWS_WITH(from("mls: {radius: -1}"), Contains("mls.radius"));
  CHECK_THROWS_WITH(from("", {"pilot.type=pcsd", "pilot.pipeline.phases=9"}), Contains("pilot.pipeline.phases"));
}
