#pragma once
/// One registry per stage interface: a `type:` name → a factory taking that stage's YAML section.
///
/// An implementation is a class with a nested `Params` struct (see config.hpp) and a constructor taking it:
///
///   class MyLaplacian : public pcsd::Laplacian {
///    public:
///     struct Params { int k = 10; template <class V> void visit(V& v) { v("k", k, "neighbours", at_least(2)); } };
///     explicit MyLaplacian(const Params& p);
///     ...
///   };
///   pcsd::registry<pcsd::Laplacian>().add<MyLaplacian>("my_laplacian", "what it is");
///
/// Built-ins are added by pcsd::register_builtins() (an explicit call, not static initialisers, which
/// static libraries drop). An interface names its stage with `static constexpr const char* stage_name`.
#include "pcsd/core/config.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pcsd {

template <class I>
class Registry;
/// The process-wide registry of interface I.
template <class I>
Registry<I>& registry();

/// A validated stage choice: the registered type and its resolved parameters (defaults filled in).
/// As a config field, it reads a section `{type: name, <params>}` (or the shorthand `name`).
template <class I>
struct StageSpec {
  std::string type;
  YAML::Node params{YAML::NodeType::Map};

  StageSpec() = default;
  explicit StageSpec(std::string default_type) : type(std::move(default_type)) {}
  // A YAML::Node is a handle, and assigning to one writes through to the node it shares: copies share
  // nothing, or a phase's own parameters (phase1.sampling…) would overwrite the shared section's.
  StageSpec(const StageSpec& o) : type(o.type), params(YAML::Clone(o.params)) {}
  StageSpec& operator=(const StageSpec& o) {
    type = o.type;
    params.reset(YAML::Clone(o.params));
    return *this;
  }
  /// A new instance (params re-validated, so a hand-built spec is checked too).
  std::unique_ptr<I> make() const { return registry<I>().create(type, params); }
};

template <class I>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<I>(const config::Section&)>;
  /// Validates a parameter section (keys in `extra` belong to someone else and are skipped), and
  /// returns it with defaults filled in.
  using Resolver = std::function<YAML::Node(const config::Section&, const std::vector<const char*>& extra)>;
  using Documenter = std::function<std::vector<config::FieldDoc>()>;
  struct Entry {
    std::string name;
    std::string summary;
    Resolver resolve;
    Factory create;    ///< builds an instance from a parameter section
    Documenter params;  ///< the parameters with their defaults and docs
  };

  explicit Registry(std::string stage) : stage_(std::move(stage)) {}

  /// Registers Impl (with nested Params) under `name`.
  template <class Impl>
  void add(const std::string& name, const std::string& summary) {
    using P = typename Impl::Params;
    add(Entry{
        name, summary,
        [](const config::Section& s, const std::vector<const char*>& extra) {
          return config::to_yaml(config::parse<P>(s, extra));
        },
        [](const config::Section& s) -> std::unique_ptr<I> { return std::make_unique<Impl>(config::parse<P>(s)); },
        [] { return config::describe(P{}); }});
  }
  /// Registers a hand-made entry (bindings whose parameters are not a C++ struct).
  void add(Entry entry) {
    if (entries_.count(entry.name)) throw ConfigError(stage_ + " '" + entry.name + "' is already registered");
    std::string name = entry.name;
    entries_.emplace(std::move(name), std::move(entry));
  }
  /// Unregisters `name` (a binding replacing its own plug-in); false if it was not registered.
  bool remove(const std::string& name) { return entries_.erase(name) != 0; }
  bool contains(const std::string& name) const { return entries_.count(name) != 0; }
  /// Registered names, sorted.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& kv : entries_) out.push_back(kv.first);
    return out;
  }
  const Entry& entry(const std::string& name) const {
    const auto it = entries_.find(name);
    if (it == entries_.end()) throw ConfigError(unknown(name));
    return it->second;
  }
  const std::string& stage() const { return stage_; }
  /// "unknown <stage> type 'x' (registered: a, b)".
  std::string unknown(const std::string& name) const {
    std::string list;
    for (const auto& kv : entries_) list += (list.empty() ? "" : ", ") + kv.first;
    return "unknown " + stage_ + " type '" + name + "' (registered: " + (list.empty() ? "none" : list) + ")";
  }

  /// Reads `{type: …, params…}` at `section` (absent → default_type with default parameters); keys in
  /// `extra` belong to the caller and are not the implementation's.
  StageSpec<I> resolve(const config::Section& section, const std::string& default_type,
                       const std::vector<const char*>& extra = {}) const {
    StageSpec<I> spec(default_type);
    config::Section params = section;
    const YAML::Node& n = section.node;
    if (n.IsScalar()) {  // shorthand: `laplacian: belkin`
      spec.type = n.Scalar();
      params.node = YAML::Node(YAML::NodeType::Map);
    } else if (n.IsMap() && n["type"]) {
      if (!n["type"].IsScalar()) section.fail("type", config::detail::type_error(n["type"], "a registered name"));
      spec.type = n["type"].Scalar();
    } else if (n.IsDefined() && !n.IsNull() && !n.IsMap()) {
      section.fail("", config::detail::type_error(n, "a section with `type:`"));
    }
    if (!contains(spec.type)) {
      if (n.IsScalar()) section.fail("", unknown(spec.type));
      section.fail("type", unknown(spec.type));
    }
    std::vector<const char*> skip = extra;
    skip.push_back("type");  // the stage section's own key
    spec.params = entries_.at(spec.type).resolve(params, skip);
    return spec;
  }
  /// Builds `type` from a parameter map.
  std::unique_ptr<I> create(const std::string& type, const YAML::Node& params, const std::string& path = {}) const {
    return entry(type).create(config::Section{params, path});
  }

 private:
  std::string stage_;
  std::map<std::string, Entry> entries_;
};

template <class I>
Registry<I>& registry() {
  static Registry<I> instance(I::stage_name);
  return instance;
}

/// A stage choice whose section also holds settings shared by every implementation (e.g. the
/// `similarity` section: `window`, `mu`, `max_group` beside the matcher's own parameters).
template <class Common, class I>
struct StageWith {
  Common common;
  StageSpec<I> stage;
  StageWith() = default;
  explicit StageWith(std::string default_type) : stage(std::move(default_type)) {}
};

namespace config {
/// The keys a visitable struct declares.
class KeyLister {
 public:
  template <class T, class... Checks>
  void operator()(const char* key, T&, const char*, const Checks&...) {
    keys.push_back(key);
  }
  std::vector<const char*> keys;
};

template <class I>
struct Codec<StageSpec<I>> {
  static constexpr bool always_read = true;
  static void read(const Section& s, const char* key, const YAML::Node& n, StageSpec<I>& v) {
    v = registry<I>().resolve(Section{n, s.key_path(key), s.source}, v.type);
  }
  static YAML::Node write(const StageSpec<I>& v) {
    YAML::Node n(YAML::NodeType::Map);
    n["type"] = v.type;
    for (const auto& kv : v.params) n[kv.first.Scalar()] = kv.second;
    return n;
  }
};

template <class Common, class I>
struct Codec<StageWith<Common, I>> {
  static constexpr bool always_read = true;
  static void read(const Section& s, const char* key, const YAML::Node& n, StageWith<Common, I>& v) {
    const Section section{n, s.key_path(key), s.source};
    KeyLister common_keys;
    Common defaults;
    defaults.visit(common_keys);
    v.stage = registry<I>().resolve(section, v.stage.type, common_keys.keys);
    std::vector<std::string> own;  // the implementation's keys, kept alive for the c_str()s below
    for (const auto& kv : v.stage.params) own.push_back(kv.first.Scalar());
    std::vector<const char*> skip{"type"};
    for (const auto& k : own) skip.push_back(k.c_str());
    v.common = section.node.IsScalar() ? Common{} : parse<Common>(section, skip);
  }
  static YAML::Node write(const StageWith<Common, I>& v) {
    YAML::Node n = Codec<StageSpec<I>>::write(v.stage);
    for (const auto& kv : to_yaml(v.common)) n[kv.first.Scalar()] = kv.second;
    return n;
  }
};

}  // namespace config

}  // namespace pcsd
