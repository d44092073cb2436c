#include "pcsd/core/registry.hpp"

#include <catch2/catch.hpp>

using namespace pcsd;

namespace {

/// A stage interface of the tests' own, so the tests do not depend on what is built in.
class Greeter {
 public:
  static constexpr const char* stage_name = "greeter";
  virtual ~Greeter() = default;
  virtual std::string greet() const = 0;
};

class Hello : public Greeter {
 public:
  struct Params {
    std::string name = "world";
    int times = 1;
    template <class V>
    void visit(V& v) {
      v("name", name, "who");
      v("times", times, "how often", config::at_least(1));
    }
  };
  explicit Hello(const Params& p) : p_(p) {}
  std::string greet() const override {
    std::string s;
    for (int i = 0; i < p_.times; ++i) s += "hello " + p_.name + ";";
    return s;
  }

 private:
  Params p_;
};

class Silent : public Greeter {
 public:
  struct Params {
    template <class V>
    void visit(V&) {}
  };
  explicit Silent(const Params&) {}
  std::string greet() const override { return ""; }
};

struct Holder {
  StageSpec<Greeter> greeter{"hello"};
  template <class V>
  void visit(V& v) {
    v("greeter", greeter, "the greeter");
  }
};

Registry<Greeter>& greeters() {
  static bool once = [] {
    registry<Greeter>().add<Hello>("hello", "says hello");
    registry<Greeter>().add<Silent>("silent", "says nothing");
    return true;
  }();
  (void)once;
  return registry<Greeter>();
}

config::Section yaml(const std::string& text) { return config::Section{YAML::Load(text), ""}; }

}  // namespace

TEST_CASE("registry lists names, creates by name, rejects duplicates", "[registry]") {
  auto& r = greeters();
  CHECK(r.names() == std::vector<std::string>{"hello", "silent"});
  CHECK(r.contains("hello"));
  CHECK(r.create("hello", YAML::Load("{name: you, times: 2}"))->greet() == "hello you;hello you;");
  CHECK_THROWS_AS(r.add<Silent>("silent", "again"), ConfigError);
}

TEST_CASE("a stage section is resolved with its defaults and validated", "[registry]") {
  greeters();
  SECTION("absent section: default type and parameters") {
    const Holder h = config::parse<Holder>(yaml("{}"));
    CHECK(h.greeter.type == "hello");
    CHECK(h.greeter.params["times"].as<int>() == 1);
    CHECK(h.greeter.make()->greet() == "hello world;");
  }
  SECTION("type and parameters") {
    const Holder h = config::parse<Holder>(yaml("greeter: {type: hello, times: 3}"));
    CHECK(h.greeter.make()->greet() == "hello world;hello world;hello world;");
    const YAML::Node back = config::to_yaml(h);
    CHECK(back["greeter"]["type"].as<std::string>() == "hello");
    CHECK(back["greeter"]["name"].as<std::string>() == "world");
  }
  SECTION("shorthand") {
    const Holder h = config::parse<Holder>(yaml("greeter: silent"));
    CHECK(h.greeter.type == "silent");
  }
  SECTION("unknown type lists the registered names") {
    CHECK_THROWS_WITH(config::parse<Holder>(yaml("greeter: {type: shout}")),
                      Catch::Contains("greeter.type") && Catch::Contains("unknown greeter type 'shout'") &&
                          Catch::Contains("registered: hello, silent"));
  }
  SECTION("parameters of the chosen type are strict") {
    CHECK_THROWS_WITH(config::parse<Holder>(yaml("greeter: {type: silent, times: 2}")),
                      Catch::Contains("greeter.times") && Catch::Contains("unknown key"));
    CHECK_THROWS_WITH(config::parse<Holder>(yaml("greeter: {times: 0}")),
                      Catch::Contains("greeter.times") && Catch::Contains(">= 1"));
  }
}
