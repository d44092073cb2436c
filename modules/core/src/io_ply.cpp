// PLY (Turk 1994): ASCII and binary little/big endian bodies, any scalar property types.
#include "io_internal.hpp"

#include <cstring>
#include <limits>

namespace pcsd::io::detail {
namespace {

enum class Scalar { i8, u8, i16, u16, i32, u32, f32, f64 };

bool scalar_of(std::string_view name, Scalar& s) {
  static const std::pair<const char*, Scalar> table[] = {
      {"char", Scalar::i8},    {"int8", Scalar::i8},     {"uchar", Scalar::u8},   {"uint8", Scalar::u8},
      {"short", Scalar::i16},  {"int16", Scalar::i16},   {"ushort", Scalar::u16}, {"uint16", Scalar::u16},
      {"int", Scalar::i32},    {"int32", Scalar::i32},   {"uint", Scalar::u32},   {"uint32", Scalar::u32},
      {"float", Scalar::f32},  {"float32", Scalar::f32}, {"double", Scalar::f64}, {"float64", Scalar::f64}};
  for (const auto& [n, v] : table)
    if (name == n) return s = v, true;
  return false;
}

std::size_t size_of(Scalar s) {
  switch (s) {
    case Scalar::i8: case Scalar::u8: return 1;
    case Scalar::i16: case Scalar::u16: return 2;
    case Scalar::i32: case Scalar::u32: case Scalar::f32: return 4;
    case Scalar::f64: return 8;
  }
  return 0;
}

bool is_integer(Scalar s) { return s != Scalar::f32 && s != Scalar::f64; }

struct Property {
  std::string name;
  Scalar type = Scalar::f64;
  bool list = false;
  Scalar count_type = Scalar::u8;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> props;
  std::size_t header_line = 0;
};

enum class Encoding { ascii, le, be };

struct Header {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;
  std::size_t body_line = 0;  // number of header lines (ASCII bodies count lines from here)
};

Header parse_header(const std::string& path, const std::string& bytes) {
  Header h;
  LineReader lines(bytes);
  std::string_view line;
  std::vector<std::string_view> tok;
  if (!lines.next(line) || line != "ply") fail_at_line(path, 1, "not a PLY file (first line must be 'ply')");
  bool have_format = false;
  for (;;) {
    if (!lines.next(line)) fail_at_line(path, lines.line(), "PLY header has no 'end_header'");
    split(line, tok);
    if (tok.empty()) continue;
    const std::size_t ln = lines.line();
    if (tok[0] == "comment" || tok[0] == "obj_info") continue;
    if (tok[0] == "end_header") break;
    if (tok[0] == "format") {
      if (tok.size() != 3) fail_at_line(path, ln, "bad 'format' line");
      if (have_format) fail_at_line(path, ln, "a second 'format' line");
      if (tok[1] == "ascii") h.encoding = Encoding::ascii;
      else if (tok[1] == "binary_little_endian") h.encoding = Encoding::le;
      else if (tok[1] == "binary_big_endian") h.encoding = Encoding::be;
      else fail_at_line(path, ln, "unknown PLY format '" + std::string(tok[1]) + "'");
      have_format = true;
    } else if (tok[0] == "element") {
      std::size_t count = 0;
      if (tok.size() != 3 || !parse_int(tok[2], count))
        fail_at_line(path, ln, "bad 'element' line (expected: element NAME COUNT)");
      // A repeated element would be ambiguous (which 'vertex' holds the points?), so it is refused.
      for (const Element& e : h.elements)
        if (e.name == tok[1])
          fail_at_line(path, ln, fmt::format("element '{}' declared again (first on line {})", e.name, e.header_line));
      h.elements.push_back({std::string(tok[1]), count, {}, ln});
    } else if (tok[0] == "property") {
      if (h.elements.empty()) fail_at_line(path, ln, "'property' before any 'element'");
      Property p;
      if (tok.size() == 5 && tok[1] == "list") {
        p.list = true;
        if (!scalar_of(tok[2], p.count_type) || !is_integer(p.count_type))
          fail_at_line(path, ln, "bad list count type '" + std::string(tok[2]) + "'");
        if (!scalar_of(tok[3], p.type)) fail_at_line(path, ln, "unknown property type '" + std::string(tok[3]) + "'");
        p.name = tok[4];
      } else if (tok.size() == 3) {
        if (!scalar_of(tok[1], p.type)) fail_at_line(path, ln, "unknown property type '" + std::string(tok[1]) + "'");
        p.name = tok[2];
      } else {
        fail_at_line(path, ln, "bad 'property' line");
      }
      h.elements.back().props.push_back(p);
    } else {
      fail_at_line(path, ln, "unexpected PLY header line '" + std::string(line) + "'");
    }
  }
  if (!have_format) fail_at_line(path, 2, "PLY header has no 'format' line");
  h.body_offset = lines.position();
  h.body_line = lines.line();
  return h;
}

/// Reads values from the body, ASCII or binary, reporting positions in errors.
class Body {
 public:
  Body(const std::string& path, const std::string& bytes, const Header& h)
      : path_(path), bytes_(bytes), enc_(h.encoding), pos_(h.body_offset), line_(h.body_line + 1) {}

  std::size_t remaining() const { return bytes_.size() - std::min(pos_, bytes_.size()); }
  /// The element and item being read, for error messages (formatted only on failure).
  void at(const Element* e, std::size_t item) { element_ = e, item_ = item; }

  double value(Scalar type) {
    if (enc_ == Encoding::ascii) return ascii_value(type);
    const std::size_t n = size_of(type);
    if (pos_ + n > bytes_.size()) fail_at_byte(path_, pos_, "truncated binary body (" + where() + ")");
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, n);
    pos_ += n;
    const bool swap = enc_ == Encoding::be;  // this machine is little endian (checked in the reader)
    if (swap)
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (type) {
      case Scalar::i8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
      case Scalar::u8: { std::uint8_t v; std::memcpy(&v, b, 1); return v; }
      case Scalar::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case Scalar::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Scalar::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case Scalar::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Scalar::f32: { float v; std::memcpy(&v, b, 4); return v; }
      case Scalar::f64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0.0;
  }

  [[noreturn]] void fail(const std::string& what) const {
    const std::string msg = what + " (" + where() + ")";
    if (enc_ == Encoding::ascii) fail_at_line(path_, line_, msg);
    fail_at_byte(path_, pos_, msg);
  }

 private:
  std::string where() const {
    return element_ ? fmt::format("element '{}' item {} of {}", element_->name, item_ + 1, element_->count) : "";
  }
  double ascii_value(Scalar type) {
    // Skip whitespace, counting lines.
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      if (bytes_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= bytes_.size()) fail_at_line(path_, line_, "unexpected end of file (" + where() + ")");
    std::size_t end = pos_;
    while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[end]))) ++end;
    const std::string_view token(bytes_.data() + pos_, end - pos_);
    double v = 0.0;
    bool ok;
    if (is_integer(type)) {
      std::int64_t i = 0;
      ok = parse_int(token, i);
      v = static_cast<double>(i);
    } else {
      ok = parse_double(token, v) || token == "nan" || token == "inf" || token == "-inf";
      if (token == "nan") v = std::numeric_limits<double>::quiet_NaN();
      if (token == "inf") v = std::numeric_limits<double>::infinity();
      if (token == "-inf") v = -std::numeric_limits<double>::infinity();
      if (type == Scalar::f32) v = static_cast<float>(v);  // the value a float property holds
    }
    if (!ok) fail(fmt::format("'{}' is not {}", token, is_integer(type) ? "an integer" : "a number"));
    pos_ = end;
    return v;
  }

  const std::string& path_;
  const std::string& bytes_;
  Encoding enc_;
  std::size_t pos_;
  std::size_t line_;
  const Element* element_ = nullptr;
  std::size_t item_ = 0;
};

int index_of(const Element& e, const char* name) {
  for (std::size_t i = 0; i < e.props.size(); ++i)
    if (e.props[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

RawGeometry read_ply(const std::string& path, const std::string& bytes) {
  static_assert(sizeof(double) == 8 && sizeof(float) == 4, "IEEE scalars expected");
  {
    const std::uint16_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    PCSD_CHECK(first == 1, "the PLY reader assumes a little-endian machine");
  }
  const Header h = parse_header(path, bytes);
  RawGeometry g;
  Body body(path, bytes, h);
  bool have_vertices = false;

  for (const Element& e : h.elements) {
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    // A count the body cannot hold is reported before anything is allocated for it.
    std::size_t item_bytes = 0;  // the least an item can take: binary sizes, or "0 " per ASCII value
    for (const Property& p : e.props)
      item_bytes += h.encoding == Encoding::ascii ? 2 : size_of(p.list ? p.count_type : p.type);
    if (item_bytes > 0 && e.count > (body.remaining() + 1) / item_bytes)
      fail_at_line(path, e.header_line,
                   fmt::format("{}: element '{}' declares {} items, which need at least {} bytes, but only {} follow",
                               h.encoding == Encoding::ascii ? "file ends early" : "truncated binary body", e.name,
                               e.count, e.count * item_bytes, body.remaining()));
    int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, iface = -1;
    if (is_vertex) {
      if (e.count > kMaxPoints) fail_at_line(path, e.header_line, "too many vertices");
      ix = index_of(e, "x"), iy = index_of(e, "y"), iz = index_of(e, "z");
      if (ix < 0 || iy < 0 || iz < 0) fail_at_line(path, e.header_line, "element 'vertex' lacks x, y or z");
      for (int i : {ix, iy, iz})
        if (e.props[static_cast<std::size_t>(i)].list)
          fail_at_line(path, e.header_line, "vertex coordinate '" + e.props[static_cast<std::size_t>(i)].name + "' is a list property");
      inx = index_of(e, "nx"), iny = index_of(e, "ny"), inz = index_of(e, "nz");
      const bool normals = inx >= 0 && iny >= 0 && inz >= 0 && !e.props[static_cast<std::size_t>(inx)].list &&
                           !e.props[static_cast<std::size_t>(iny)].list && !e.props[static_cast<std::size_t>(inz)].list;
      if (!normals) inx = iny = inz = -1;
      g.vertices.resize(e.count);
      if (normals) g.normals.resize(e.count);
      have_vertices = true;
    }
    if (is_face) {
      iface = index_of(e, "vertex_indices");
      if (iface < 0) iface = index_of(e, "vertex_index");
      if (iface >= 0 && !e.props[static_cast<std::size_t>(iface)].list) iface = -1;
    }
    // An element without properties holds nothing to read, however many items it declares (found by
    // fuzz_ply: 6·10¹⁷ empty items kept the reader busy for good).
    if (e.props.empty()) continue;
    std::vector<double> values(e.props.size());
    std::vector<std::int64_t> polygon;
    for (std::size_t item = 0; item < e.count; ++item) {
      body.at(&e, item);
      for (std::size_t p = 0; p < e.props.size(); ++p) {
        const Property& prop = e.props[p];
        if (!prop.list) {
          values[p] = body.value(prop.type);
          continue;
        }
        const double count = body.value(prop.count_type);
        if (count < 0 || count > 1e6) body.fail(fmt::format("bad list length {}", count));
        const bool keep = static_cast<int>(p) == iface;
        if (keep) polygon.clear();
        for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) {
          const double v = body.value(prop.type);
          if (!keep) continue;
          // Cast only what an int64 holds: a float-typed index of 1e30 or NaN is UB to convert (fuzz_ply).
          if (!(v >= 0 && v < 4294967295.0)) body.fail(fmt::format("bad vertex index {}", v));
          polygon.push_back(static_cast<std::int64_t>(v));
        }
      }
      if (is_vertex) {
        const Vec3 p(values[static_cast<std::size_t>(ix)], values[static_cast<std::size_t>(iy)],
                     values[static_cast<std::size_t>(iz)]);
        if (!p.allFinite()) body.fail("non-finite vertex coordinate (NaN or Inf)");
        g.vertices[item] = p;
        if (inx >= 0)
          g.normals[item] = Vec3(values[static_cast<std::size_t>(inx)], values[static_cast<std::size_t>(iny)],
                                 values[static_cast<std::size_t>(inz)]);
      }
      if (iface >= 0) {
        if (polygon.size() < 3) body.fail("a face needs at least 3 vertices");
        add_polygon(polygon, g.triangles);
      }
    }
  }
  if (!have_vertices) fail_at_line(path, 1, "PLY file has no 'vertex' element");
  check_triangles(path, g);
  return g;
}

std::string write_ply(const Cloud& cloud, PlyEncoding encoding, bool as_float) {
  const char* type = as_float ? "float" : "double";
  std::string out = "ply\nformat ";
  out += encoding == PlyEncoding::ascii                  ? "ascii"
         : encoding == PlyEncoding::binary_little_endian ? "binary_little_endian"
                                                         : "binary_big_endian";
  out += " 1.0\ncomment written by pcsd\n";
  out += fmt::format("element vertex {}\n", cloud.size());
  for (const char* n : {"x", "y", "z"}) out += fmt::format("property {} {}\n", type, n);
  if (cloud.has_normals())
    for (const char* n : {"nx", "ny", "nz"}) out += fmt::format("property {} {}\n", type, n);
  out += "end_header\n";
  // Binary bodies have a known size: reserved, the string never grows by copying (which held up to
  // 2.5x the body at once).
  if (encoding != PlyEncoding::ascii)
    out.reserve(out.size() + cloud.size() * (cloud.has_normals() ? 6 : 3) * (as_float ? 4 : 8));
  auto put = [&](double v) {
    if (encoding == PlyEncoding::ascii) {
      out += as_float ? fmt::format("{}", static_cast<float>(v)) : fmt::format("{}", v);
      return;
    }
    unsigned char b[8];
    const std::size_t n = as_float ? 4 : 8;
    if (as_float) {
      const float f = static_cast<float>(v);
      std::memcpy(b, &f, 4);
    } else {
      std::memcpy(b, &v, 8);
    }
    if (encoding == PlyEncoding::binary_big_endian)
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    out.append(reinterpret_cast<const char*>(b), n);
  };
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      if (encoding == PlyEncoding::ascii && d) out += ' ';
      put(cloud.points[i][d]);
    }
    if (cloud.has_normals())
      for (int d = 0; d < 3; ++d) {
        if (encoding == PlyEncoding::ascii) out += ' ';
        put(cloud.normals[i][d]);
      }
    if (encoding == PlyEncoding::ascii) out += '\n';
  }
  return out;
}

}  // namespace pcsd::io::detail
