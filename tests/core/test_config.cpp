#include "pcsd/core/config.hpp"
#include "pcsd/core/registry.hpp"
#include "support/files.hpp"

#include <catch2/catch.hpp>

using namespace pcsd;
using namespace pcsd::config;

namespace {

struct Inner {
  double radius = 2.0;
  std::string units = "spacing";
  template <class V>
  void visit(V& v) {
    v("radius", radius, "a radius", positive());
    v("units", units, "its units", one_of({"spacing", "absolute"}));
  }
};

struct Outer {
  int count = 3;
  bool flag = false;
  std::uint64_t seed = 7;
  AutoNumber sigma;
  std::vector<double> grid{1.0, 2.0};
  Inner inner;
  template <class V>
  void visit(V& v) {
    v("count", count, "a count", between(1, 10));
    v("flag", flag, "a flag");
    v("seed", seed, "a seed");
    v("sigma", sigma, "a sigma", positive());
    v("grid", grid, "a grid", positive());
    v("inner", inner, "a section");
  }
};

Section from_text(const std::string& yaml, const std::string& file = "test.yaml") {
  auto src = std::make_shared<Source>();
  src->file = file;
  return Section{YAML::Load(yaml), "", src};
}

std::string error_of(const std::string& yaml) {
  try {
    parse<Outer>(from_text(yaml));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("missing keys keep the defaults, present keys are read", "[config]") {
  const Outer o = parse<Outer>(from_text("count: 5\ninner: {radius: 0.5}\nsigma: 0.01\ngrid: [3, 4.5]"));
  CHECK(o.count == 5);
  CHECK_FALSE(o.flag);
  CHECK(o.seed == 7);
  CHECK_FALSE(o.sigma.automatic);
  CHECK(o.sigma.value == 0.01);
  CHECK(o.grid == std::vector<double>{3.0, 4.5});
  CHECK(o.inner.radius == 0.5);
  CHECK(o.inner.units == "spacing");
  CHECK(parse<Outer>(from_text("sigma: auto")).sigma.automatic);
  CHECK(parse<Outer>(from_text("{}")).count == 3);
}

TEST_CASE("unknown keys are errors naming the key path and the accepted keys", "[config]") {
  const std::string e = error_of("inner:\n  radiuss: 1\n");
  CHECK_THAT(e, Catch::Contains("inner.radiuss"));
  CHECK_THAT(e, Catch::Contains("test.yaml:2"));
  CHECK_THAT(e, Catch::Contains("did you mean 'radius'"));
  CHECK_THAT(e, Catch::Contains("accepted: radius, units"));
  CHECK_THAT(error_of("bogus: 1"), Catch::Contains("bogus") && Catch::Contains("unknown key"));
}

TEST_CASE("wrong types are errors naming the key and the value", "[config]") {
  CHECK_THAT(error_of("count: abc"), Catch::Contains("count") && Catch::Contains("expected an integer, got 'abc'"));
  CHECK_THAT(error_of("count: 1.5"), Catch::Contains("expected an integer"));
  CHECK_THAT(error_of("flag: maybe"), Catch::Contains("flag") && Catch::Contains("true or false"));
  CHECK_THAT(error_of("seed: -1"), Catch::Contains("seed") && Catch::Contains("non-negative integer"));
  CHECK_THAT(error_of("sigma: loud"), Catch::Contains("sigma") && Catch::Contains("a number or `auto`"));
  CHECK_THAT(error_of("inner: 3"), Catch::Contains("inner") && Catch::Contains("expected a section"));
  CHECK_THAT(error_of("grid: 3"), Catch::Contains("grid") && Catch::Contains("a list"));
  CHECK_THAT(error_of("inner: {radius: .nan}"), Catch::Contains("inner.radius") && Catch::Contains("finite number"));
  CHECK_THAT(error_of("count:"), Catch::Contains("count") && Catch::Contains("no value"));
}

TEST_CASE("out-of-range values are errors naming the key, the range and the value", "[config]") {
  CHECK_THAT(error_of("count: 0"), Catch::Contains("count") && Catch::Contains("in [1, 10]") && Catch::Contains("got 0"));
  CHECK_THAT(error_of("inner: {radius: -1}"), Catch::Contains("inner.radius") && Catch::Contains("must be > 0"));
  CHECK_THAT(error_of("inner: {radius: 0}"), Catch::Contains("must be > 0, got 0"));
  CHECK_THAT(error_of("sigma: -0.1"), Catch::Contains("sigma"));
  CHECK_THAT(error_of("grid: [1, -2]"), Catch::Contains("grid") && Catch::Contains("every element"));
  CHECK_THAT(error_of("inner: {units: parsecs}"),
             Catch::Contains("inner.units") && Catch::Contains("one of spacing, absolute") && Catch::Contains("parsecs"));
}

TEST_CASE("command-line assignments override and create keys", "[config]") {
  YAML::Node root = YAML::Load("count: 2\ninner: {radius: 1}");
  Source src;
  apply_assignment(root, "inner.units=absolute", src);
  apply_assignment(root, "count=4", src);
  apply_assignment(root, "grid=[5, 6]", src);
  const Outer o = parse<Outer>(Section{root, "", std::make_shared<Source>(src)});
  CHECK(o.count == 4);
  CHECK(o.inner.units == "absolute");
  CHECK(o.inner.radius == 1.0);
  CHECK(o.grid == std::vector<double>{5.0, 6.0});

  SECTION("errors from overridden keys say --set") {
    YAML::Node r2 = YAML::Load("{}");
    Source s2;
    apply_assignment(r2, "inner.radius=-3", s2);
    try {
      parse<Outer>(Section{r2, "", std::make_shared<Source>(s2)});
      FAIL("expected an error");
    } catch (const ConfigError& e) {
      CHECK_THAT(e.what(), Catch::Contains("inner.radius (--set)"));
    }
  }
  SECTION("malformed assignments are errors") {
    Source s3;
    CHECK_THROWS_WITH(apply_assignment(root, "count", s3), Catch::Contains("expected key.path=value"));
    CHECK_THROWS_WITH(apply_assignment(root, "=3", s3), Catch::Contains("expected key.path=value"));
    CHECK_THROWS_WITH(apply_assignment(root, "a..b=3", s3), Catch::Contains("empty name"));
    CHECK_THROWS_WITH(apply_assignment(root, "count.x=3", s3), Catch::Contains("'count' is a value"));
  }
}

TEST_CASE("the resolved config round-trips through YAML text", "[config]") {
  const Outer o = parse<Outer>(from_text("count: 9\ninner: {units: absolute}\nsigma: 0.25"));
  const std::string text = emit(to_yaml(o));
  const Outer back = parse<Outer>(from_text(text));
  CHECK(emit(to_yaml(back)) == text);
  CHECK(back.count == 9);
  CHECK(back.sigma.value == 0.25);
  CHECK(back.inner.units == "absolute");
}

TEST_CASE("config files: missing, not YAML, not a map", "[config]") {
  test::TempDir dir;
  CHECK_THROWS_WITH(load(dir.file("none.yaml"), {}), Catch::Contains("none.yaml") && Catch::Contains("cannot open"));
  test::write_bytes(dir.file("bad.yaml"), "a: [1, 2\nb: }\n");
  CHECK_THROWS_WITH(load(dir.file("bad.yaml"), {}), Catch::Contains("bad.yaml") && Catch::Contains("not valid YAML"));
  test::write_bytes(dir.file("list.yaml"), "- 1\n- 2\n");
  CHECK_THROWS_WITH(load(dir.file("list.yaml"), {}), Catch::Contains("list.yaml") && Catch::Contains("top level"));
  test::write_bytes(dir.file("empty.yaml"), "");
  CHECK(load(dir.file("empty.yaml"), {}).node.IsMap());
}

TEST_CASE("an in-memory map loads like a file: extends, assignments, messages without a file", "[config]") {
  test::TempDir dir;
  test::write_bytes(dir.file("base.yaml"), "count: 4\ninner:\n  radius: 3\n  units: absolute\n");
  YAML::Node root(YAML::NodeType::Map);
  root["extends"] = dir.file("base.yaml");
  root["inner"]["radius"] = "5";
  const Section s = load_map(root, {"count=6"});
  const Outer o = parse<Outer>(s);
  CHECK(o.count == 6);                  // the assignment wins
  CHECK(o.inner.radius == 5.0);         // the map wins over its base
  CHECK(o.inner.units == "absolute");  // inherited
  CHECK_FALSE(root["count"]);           // the caller's map is not modified
  root["inner"]["radius"] = "-1";
  CHECK_THROWS_WITH(parse<Outer>(load_map(root, {})), "inner.radius: must be > 0, got -1");
  root["extends"] = dir.file("none.yaml");
  CHECK_THROWS_WITH(load_map(root, {}), Catch::Contains("none.yaml") && Catch::Contains("cannot open"));
}

TEST_CASE("the describer lists parameters with defaults and constraints", "[config]") {
  const auto rows = describe(Outer{});
  REQUIRE(rows.size() == 7);
  CHECK(rows[0].key == "count");
  CHECK(rows[0].value == "3");
  CHECK(rows[0].constraint == "in [1, 10]");
  CHECK(rows[5].key == "inner.radius");
  CHECK(rows[6].constraint == "one of spacing, absolute");
}
