#pragma once
/// Strict YAML configuration. A parameter struct lists its fields once, in a visit() template:
///
///   struct Params {
///     double radius = 4.0;
///     template <class V> void visit(V& v) { v("radius", radius, "neighbourhood radius (× spacing)", positive()); }
///   };
///
/// and Reader (YAML → struct, strict), Writer (struct → YAML, for the resolved config) and Describer
/// (parameter listings) all walk the same list. Missing keys keep the struct's defaults; unknown keys,
/// wrong types and out-of-range values are ConfigErrors naming the key path and where it was set.
#include "pcsd/core/error.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

namespace pcsd::config {

/// Where values came from: the config file(s) and the key paths set on the command line.
struct Source {
  std::string file;                  ///< the file given, empty when there is none
  std::set<std::string> overridden;  ///< key paths given with --set
  std::map<std::string, std::string> origin;  ///< key path → the file (of an `extends:` chain) that set it
  /// The file a key path's value came from (its own entry or its nearest section's); `file` otherwise.
  const std::string& file_of(const std::string& path) const;
};

/// A (possibly absent) map node and its key path.
struct Section {
  YAML::Node node;  ///< a map; null or undefined means "empty"
  std::string path;  ///< "" for the root
  std::shared_ptr<const Source> source = std::make_shared<Source>();

  std::string key_path(const std::string& key) const { return path.empty() ? key : path + "." + key; }
  /// The sub-section at `key` (absent → empty).
  Section child(const std::string& key) const;
  /// "mls.radius (configs/x.yaml:4)" / "mls.radius (--set)" / "mls.radius".
  std::string describe(const std::string& key) const;
  /// Throws ConfigError "<describe(key)>: <what>".
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
};

// ---- checks -------------------------------------------------------------------------------------------

/// Numeric range; applies to numbers and to each element of number lists.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double v) const;
  std::string describe() const;
};
inline Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
inline Range between(double lo, double hi) { return {lo, hi, false, false}; }

/// A string that must be one of a fixed set.
struct OneOf {
  std::vector<std::string> options;
};
inline OneOf one_of(std::vector<std::string> options) { return {std::move(options)}; }

/// A number, or the word `auto` (e.g. noise.sigma).
struct AutoNumber {
  bool automatic = true;
  double value = 0.0;
};

// ---- codecs: how one value type is read, written and shown ---------------------------------------------

template <class T, class Enable = void>
struct Codec;  // specialised below and next to the types that need one (StageSpec)

template <class T, class = void>
struct is_visitable : std::false_type {};

/// Codecs that must run even when the key is absent (nested sections and stage choices, whose defaults
/// have to be resolved and validated) declare `static constexpr bool always_read = true`.
template <class C, class = void>
struct always_read : std::false_type {};
template <class C>
struct always_read<C, std::void_t<decltype(C::always_read)>> : std::bool_constant<C::always_read> {};

class Reader;
class Writer;

template <class T>
struct is_visitable<T, std::void_t<decltype(std::declval<T&>().visit(std::declval<Reader&>()))>> : std::true_type {};

template <class T, class = void>
struct has_validate : std::false_type {};
template <class T>
struct has_validate<T, std::void_t<decltype(std::declval<const T&>().validate(std::declval<const Section&>()))>>
    : std::true_type {};

/// Reads a visitable struct from a section, strictly.
class Reader {
 public:
  explicit Reader(Section section);

  template <class T, class... Checks>
  void operator()(const char* key, T& value, const char* /*doc*/, const Checks&... checks) {
    known_.emplace_back(key);
    const YAML::Node n = lookup(key);
    if (!n.IsDefined() && !always_read<Codec<T>>::value) return;  // keep the default
    Codec<T>::read(section_, key, n, value);
    (check(key, value, checks), ...);
  }
  /// A key handled by the caller (e.g. a stage's `type`).
  void accept(const char* key) { known_.emplace_back(key); }
  /// Throws on any key that no field claimed.
  void finish() const;
  const Section& section() const { return section_; }

 private:
  YAML::Node lookup(const char* key) const;
  template <class T>
  void check(const char* key, const T& value, const Range& r) const {
    if constexpr (std::is_arithmetic_v<T>) {
      if (!r.contains(static_cast<double>(value))) section_.fail(key, "must be " + r.describe() + ", got " + show(value));
    } else if constexpr (std::is_same_v<T, AutoNumber>) {
      if (!value.automatic && !r.contains(value.value))
        section_.fail(key, "must be `auto` or a number " + r.describe() + ", got " + show(value.value));
    } else if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<int>>) {
      for (const auto& x : value)
        if (!r.contains(static_cast<double>(x)))
          section_.fail(key, "every element must be " + r.describe() + ", got " + show(static_cast<double>(x)));
    } else {
      static_assert(sizeof(T) == 0, "Range applies to numbers and number lists");
    }
  }
  template <class T>
  void check(const char* key, const T& value, const OneOf& o) const {
    static_assert(std::is_same_v<T, std::string>, "OneOf applies to strings");
    for (const auto& option : o.options)
      if (option == value) return;
    section_.fail(key, "must be one of " + join(o.options) + ", got '" + value + "'");
  }
  static std::string show(double v);
  static std::string join(const std::vector<std::string>& v);

  Section section_;
  std::vector<std::string> known_;
};

/// Writes a visitable struct as a YAML map (defaults included): the resolved config.
class Writer {
 public:
  template <class T, class... Checks>
  void operator()(const char* key, T& value, const char* /*doc*/, const Checks&...) {
    node[key] = Codec<T>::write(value);
  }
  YAML::Node node{YAML::NodeType::Map};
};

/// One parameter's documentation, for listings.
struct FieldDoc {
  std::string key;  ///< path relative to the listed struct
  std::string value;  ///< default, as YAML text
  std::string doc;
  std::string constraint;
};

/// Lists a visitable struct's parameters (nested sections flattened into dotted keys).
class Describer {
 public:
  explicit Describer(std::string prefix = {}) : prefix_(std::move(prefix)) {}
  template <class T, class... Checks>
  void operator()(const char* key, T& value, const char* doc, const Checks&... checks) {
    if constexpr (is_visitable<T>::value) {
      Describer inner(prefix_ + key + ".");
      value.visit(inner);
      rows.insert(rows.end(), inner.rows.begin(), inner.rows.end());
    } else {
      FieldDoc row{prefix_ + key, scalar_text(Codec<T>::write(value)), doc, {}};
      ((row.constraint += constraint(checks)), ...);
      rows.push_back(std::move(row));
    }
  }
  std::vector<FieldDoc> rows;

 private:
  static std::string scalar_text(const YAML::Node& n);
  static std::string constraint(const Range& r) { return r.describe(); }
  static std::string constraint(const OneOf& o);
  std::string prefix_;
};

/// YAML → struct (strict); runs the struct's validate(section) hook if it has one.
template <class P>
P parse(const Section& section, const std::vector<const char*>& also_accepted = {}) {
  P p;
  Reader r(section);
  for (const char* key : also_accepted) r.accept(key);
  p.visit(r);
  r.finish();
  if constexpr (has_validate<P>::value) p.validate(section);
  return p;
}

/// struct → YAML (all fields).
template <class P>
YAML::Node to_yaml(P p) {
  Writer w;
  p.visit(w);
  return w.node;
}

template <class P>
std::vector<FieldDoc> describe(P p) {
  Describer d;
  p.visit(d);
  return d.rows;
}

// ---- codecs for the common value types ------------------------------------------------------------------

namespace detail {
std::string type_error(const YAML::Node& n, const char* expected);
}

template <>
struct Codec<bool> {
  static void read(const Section& s, const char* key, const YAML::Node& n, bool& v);
  static YAML::Node write(bool v) { return YAML::Node(v ? "true" : "false"); }
};
template <>
struct Codec<int> {
  static void read(const Section& s, const char* key, const YAML::Node& n, int& v);
  static YAML::Node write(int v) { return YAML::Node(std::to_string(v)); }
};
template <>
struct Codec<std::uint64_t> {
  static void read(const Section& s, const char* key, const YAML::Node& n, std::uint64_t& v);
  static YAML::Node write(std::uint64_t v) { return YAML::Node(std::to_string(v)); }
};
template <>
struct Codec<double> {
  static void read(const Section& s, const char* key, const YAML::Node& n, double& v);
  static YAML::Node write(double v);
};
template <>
struct Codec<std::string> {
  static void read(const Section& s, const char* key, const YAML::Node& n, std::string& v);
  static YAML::Node write(const std::string& v) { return YAML::Node(v); }
};
template <>
struct Codec<AutoNumber> {
  static void read(const Section& s, const char* key, const YAML::Node& n, AutoNumber& v);
  static YAML::Node write(const AutoNumber& v) { return v.automatic ? YAML::Node("auto") : Codec<double>::write(v.value); }
};
template <class T>
struct Codec<std::vector<T>> {
  static void read(const Section& s, const char* key, const YAML::Node& n, std::vector<T>& v) {
    if (!n.IsSequence()) s.fail(key, detail::type_error(n, "a list"));
    std::vector<T> out(n.size());
    for (std::size_t i = 0; i < n.size(); ++i)
      Codec<T>::read(s, (std::string(key) + "[" + std::to_string(i) + "]").c_str(), n[i], out[i]);
    v = std::move(out);
  }
  static YAML::Node write(const std::vector<T>& v) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& x : v) n.push_back(Codec<T>::write(x));
    return n;
  }
};
/// A nested section (a struct with visit()); also list elements.
template <class T>
struct Codec<T, std::enable_if_t<is_visitable<T>::value>> {
  static constexpr bool always_read = true;
  static void read(const Section& s, const char* key, const YAML::Node& n, T& v) {
    v = parse<T>(Section{n, s.key_path(key), s.source});
  }
  static YAML::Node write(const T& v) { return to_yaml(v); }
};

/// Free-form YAML (e.g. a map of key paths to values), checked by whoever uses it.
struct Raw {
  YAML::Node node;
};
template <>
struct Codec<Raw> {
  static void read(const Section&, const char*, const YAML::Node& n, Raw& v) { v.node = n; }
  static YAML::Node write(const Raw& v) { return v.node.IsDefined() ? v.node : YAML::Node(YAML::NodeType::Null); }
};

// ---- loading --------------------------------------------------------------------------------------------

/// Loads `file` (empty: no file, all defaults) and applies `--set key.path=value` assignments; the value
/// is parsed as YAML, so lists and maps work too. The result is the root section.
/// A file may start from another: `extends: other.yaml` (relative to the file) loads that first and
/// merges this file over it, section by section; a section naming a different `type:` replaces the
/// inherited one, and a key set to `~` (null) is removed.
Section load(const std::string& file, const std::vector<std::string>& assignments);

/// load() for a top-level map built in memory (a Python dict): messages name its keys without a file
/// or line, and a relative `extends:` is taken from the working directory.
Section load_map(const YAML::Node& root, const std::vector<std::string>& assignments);

/// `over` merged onto `base` by the rules of `extends:` (neither is modified).
YAML::Node merge_over(const YAML::Node& base, const YAML::Node& over);

/// Applies one `key.path=value` to a root map, creating sections as needed.
void apply_assignment(YAML::Node& root, const std::string& assignment, Source& source);

/// Block-style YAML text of a node.
std::string emit(const YAML::Node& node);

}  // namespace pcsd::config
