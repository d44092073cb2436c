#include "pcsd/core/config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include <sys/stat.h>

namespace pcsd::config {

// ---- Section --------------------------------------------------------------------------------------------

namespace {
/// map[key] without inserting, as a plain undefined node when absent (yaml-cpp's const lookup returns an
/// "invalid" node that throws on most uses).
YAML::Node get(const YAML::Node& map, const std::string& key) {
  if (!map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& self = map;
  const YAML::Node found = self[key];
  if (!found.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node out;
  out.reset(found);
  return out;
}
}  // namespace

Section Section::child(const std::string& key) const { return Section{get(node, key), key_path(key), source}; }

const std::string& Source::file_of(const std::string& path) const {
  for (std::string p = path;;) {
    const auto it = origin.find(p);
    if (it != origin.end()) return it->second;
    const auto dot = p.find_last_of('.');
    if (dot == std::string::npos) return file;
    p.resize(dot);
  }
}

std::string Section::describe(const std::string& key) const {
  const std::string p = key.empty() ? (path.empty() ? std::string("config") : path) : key_path(key);
  for (const auto& o : source->overridden)
    if (p == o || p.rfind(o + ".", 0) == 0) return p + " (--set)";
  // The node of `key`, or of this section, gives the line.
  YAML::Node at = key.empty() ? YAML::Node(YAML::NodeType::Undefined) : get(node, key);
  if (!at.IsDefined() && node.IsDefined()) at.reset(node);
  const std::string& file = source->file_of(p);
  if (!file.empty() && at.IsDefined() && at.Mark().line >= 0) return fmt::format("{} ({}:{})", p, file, at.Mark().line + 1);
  return p;
}

void Section::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(describe(key) + ": " + what);
}

// ---- checks ---------------------------------------------------------------------------------------------

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi && !lo_open && !hi_open) return fmt::format("in [{}, {}]", lo, hi);
  std::string s;
  if (has_lo) s += fmt::format("{} {}", lo_open ? ">" : ">=", lo);
  if (has_hi) s += fmt::format("{}{} {}", has_lo ? " and " : "", hi_open ? "<" : "<=", hi);
  return s.empty() ? "a number" : s;
}

// ---- Reader ---------------------------------------------------------------------------------------------

Reader::Reader(Section section) : section_(std::move(section)) {
  const YAML::Node& n = section_.node;
  if (n.IsDefined() && !n.IsNull() && !n.IsMap())
    section_.fail("", detail::type_error(n, "a section (key: value map)"));
}

YAML::Node Reader::lookup(const char* key) const { return get(section_.node, key); }

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

void Reader::finish() const {
  if (!section_.node.IsMap()) return;
  for (const auto& kv : section_.node) {
    if (!kv.first.IsScalar()) section_.fail("", "keys must be plain names");
    const std::string key = kv.first.Scalar();
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string hint;
    std::size_t best = 3;
    for (const auto& k : known_) {
      const std::size_t d = edit_distance(key, k);
      if (d < best) best = d, hint = k;
    }
    std::string what = "unknown key";
    if (!hint.empty()) what += " (did you mean '" + hint + "'?)";
    what += known_.empty() ? "; this section takes no keys" : "; accepted: " + join(known_);
    section_.fail(key, what);
  }
}

std::string Reader::show(double v) { return fmt::format("{}", v); }

std::string Reader::join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// ---- Describer ------------------------------------------------------------------------------------------

std::string Describer::scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::string Describer::constraint(const OneOf& o) {
  std::string s = "one of ";
  for (std::size_t i = 0; i < o.options.size(); ++i) s += (i ? ", " : "") + o.options[i];
  return s;
}

// ---- codecs ---------------------------------------------------------------------------------------------

namespace detail {
namespace {
/// A value as it can be shown on one line: control bytes escaped, long values cut.
std::string printable(const std::string& text) {
  constexpr std::size_t kMax = 60;
  std::string out;
  for (const char c : text.substr(0, kMax)) {
    const auto u = static_cast<unsigned char>(c);
    out += u < 0x20 || u == 0x7f ? fmt::format("\\x{:02x}", u) : std::string(1, c);
  }
  return text.size() > kMax ? out + "..." : out;
}
}  // namespace

std::string type_error(const YAML::Node& n, const char* expected) {
  std::string got;
  if (n.IsNull()) got = "no value";
  else if (n.IsScalar()) got = "'" + printable(n.Scalar()) + "'";
  else if (n.IsSequence()) got = "a list";
  else if (n.IsMap()) got = "a section";
  else got = "nothing";
  return std::string("expected ") + expected + ", got " + got;
}
}  // namespace detail

namespace {
template <class T>
bool scalar_as(const YAML::Node& n, T& out) {
  if (!n.IsScalar()) return false;
  return YAML::convert<T>::decode(n, out);
}
}  // namespace

void Codec<bool>::read(const Section& s, const char* key, const YAML::Node& n, bool& v) {
  if (!scalar_as(n, v)) s.fail(key, detail::type_error(n, "true or false"));
}
void Codec<int>::read(const Section& s, const char* key, const YAML::Node& n, int& v) {
  if (!scalar_as(n, v)) s.fail(key, detail::type_error(n, "an integer"));
}
void Codec<std::uint64_t>::read(const Section& s, const char* key, const YAML::Node& n, std::uint64_t& v) {
  // yaml-cpp's unsigned decode wraps "-1" around; reject a sign explicitly.
  if (!n.IsScalar() || n.Scalar().find('-') != std::string::npos || !scalar_as(n, v))
    s.fail(key, detail::type_error(n, "a non-negative integer"));
}
void Codec<double>::read(const Section& s, const char* key, const YAML::Node& n, double& v) {
  if (!scalar_as(n, v) || !std::isfinite(v)) s.fail(key, detail::type_error(n, "a finite number"));
}
YAML::Node Codec<double>::write(double v) { return YAML::Node(fmt::format("{}", v)); }
void Codec<std::string>::read(const Section& s, const char* key, const YAML::Node& n, std::string& v) {
  if (!n.IsScalar()) s.fail(key, detail::type_error(n, "a name"));
  v = n.Scalar();
}
void Codec<AutoNumber>::read(const Section& s, const char* key, const YAML::Node& n, AutoNumber& v) {
  if (n.IsScalar() && n.Scalar() == "auto") {
    v = AutoNumber{true, 0.0};
    return;
  }
  double x = 0.0;
  if (!scalar_as(n, x) || !std::isfinite(x)) s.fail(key, detail::type_error(n, "a number or `auto`"));
  v = AutoNumber{false, x};
}

// ---- loading --------------------------------------------------------------------------------------------

namespace {
bool is_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}
}  // namespace

void apply_assignment(YAML::Node& root, const std::string& assignment, Source& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + assignment + ": expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  std::vector<std::string> keys;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    keys.push_back(path.substr(start, dot - start));
    if (keys.back().empty()) throw ConfigError("--set " + assignment + ": empty name in key path '" + path + "'");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node value;
  try {
    value = text.empty() ? YAML::Node(YAML::NodeType::Null) : YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + assignment + ": value is not valid YAML: " + e.msg);
  }
  YAML::Node cur;
  cur.reset(root);
  std::string walked;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    walked += (i ? "." : "") + keys[i];
    YAML::Node next = get(cur, keys[i]);
    if (!next.IsDefined() || next.IsNull()) {
      cur[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[keys[i]]);
    } else if (next.IsScalar() && is_name(next.Scalar())) {
      // A shorthand stage choice (`laplacian: belkin`) becomes a section with that type.
      const std::string type = next.Scalar();
      cur[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[keys[i]]);
      next["type"] = type;
    } else if (!next.IsMap()) {
      throw ConfigError("--set " + assignment + ": '" + walked + "' is a value, not a section");
    }
    cur.reset(next);
  }
  cur[keys.back()] = value;
  source.overridden.insert(path);
}

YAML::Node merge_over(const YAML::Node& base, const YAML::Node& over) {
  // The result shares the inputs' nodes (only merged maps are new), so values keep their file marks.
  if (!over.IsMap() || !base.IsMap()) return over;
  const YAML::Node bt = get(base, "type"), ot = get(over, "type");
  if (ot.IsDefined() && bt.IsDefined() && ot.IsScalar() && bt.IsScalar() && ot.Scalar() != bt.Scalar()) return over;
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : base)
    if (!get(over, kv.first.Scalar()).IsDefined()) out[kv.first.Scalar()] = kv.second;
  for (const auto& kv : over) {
    if (kv.second.IsNull()) continue;  // `key: ~` removes an inherited key
    const YAML::Node inherited = get(base, kv.first.Scalar());
    out[kv.first.Scalar()] = inherited.IsDefined() ? merge_over(inherited, kv.second) : kv.second;
  }
  return out;
}

namespace {

/// Records which file every key path of `node` came from.
void record_origin(const YAML::Node& node, const std::string& path, const std::string& file, Source& source) {
  if (!path.empty()) source.origin[path] = file;
  if (!node.IsMap()) return;
  for (const auto& kv : node)
    if (kv.first.IsScalar()) record_origin(kv.second, path.empty() ? kv.first.Scalar() : path + "." + kv.first.Scalar(), file, source);
}

YAML::Node expand(YAML::Node root, const std::string& file, Source& source, int depth);

YAML::Node load_file(const std::string& file, Source& source, int depth) {
  if (depth > 16) throw ConfigError("config file '" + file + "': `extends:` chain too deep (a cycle?)");
  // Only a regular file: a folder, a FIFO or /dev/zero would fail obscurely or never end.
  struct stat st{};
  if (::stat(file.c_str(), &st) != 0) throw ConfigError("config file '" + file + "': cannot open it");
  if (!S_ISREG(st.st_mode)) throw ConfigError("config file '" + file + "': not a regular file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw ConfigError("config file '" + file + "': cannot open it");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(fmt::format("config file '{}' line {}: not valid YAML: {}", file, e.mark.line + 1, e.msg));
  }
  return expand(root, file, source, depth);
}

/// A loaded top-level node, checked and merged over the file its `extends:` names.
YAML::Node expand(YAML::Node root, const std::string& file, Source& source, int depth) {
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap())
    throw ConfigError("config file '" + file + "': " + detail::type_error(root, "a map of sections at the top level"));
  record_origin(root, "", file, source);
  const YAML::Node extends = get(root, "extends");
  if (!extends.IsDefined()) return root;
  if (!extends.IsScalar() || extends.Scalar().empty())
    throw ConfigError(fmt::format("extends{}: {}", file.empty() ? "" : fmt::format(" ({}:{})", file, extends.Mark().line + 1),
                                  detail::type_error(extends, "the path of a config file")));
  std::string base = extends.Scalar();
  if (base.front() != '/') {
    const auto slash = file.find_last_of('/');
    if (slash != std::string::npos) base = file.substr(0, slash + 1) + base;
  }
  root.remove("extends");
  // Keys of this file win over the base's: record them again after the base's.
  YAML::Node merged = merge_over(load_file(base, source, depth + 1), root);
  record_origin(root, "", file, source);
  return merged;
}

}  // namespace

Section load(const std::string& file, const std::vector<std::string>& assignments) {
  auto source = std::make_shared<Source>();
  source->file = file;
  YAML::Node root(YAML::NodeType::Map);
  if (!file.empty()) root = load_file(file, *source, 0);
  for (const auto& a : assignments) apply_assignment(root, a, *source);
  return Section{root, "", source};
}

Section load_map(const YAML::Node& root, const std::vector<std::string>& assignments) {
  auto source = std::make_shared<Source>();  // no file: its keys have no line to cite
  YAML::Node merged = expand(YAML::Clone(root), "", *source, 0);
  for (const auto& a : assignments) apply_assignment(merged, a, *source);
  return Section{merged, "", source};
}

std::string emit(const YAML::Node& node) {
  YAML::Emitter e;
  e << YAML::Block << node;
  return std::string(e.c_str()) + "\n";
}

}  // namespace pcsd::config
