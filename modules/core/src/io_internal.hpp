#pragma once
// Shared by the format readers; not part of the public interface.
#include "pcsd/core/error.hpp"
#include "pcsd/core/io.hpp"
#include "pcsd/core/types.hpp"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace pcsd::io::detail {

/// What a reader found: vertices, optional normals, faces (already triangulated).
struct RawGeometry {
  Points vertices;
  Points normals;
  std::vector<std::array<Index, 3>> triangles;
};

RawGeometry read_ply(const std::string& path, const std::string& bytes);
RawGeometry read_xyz(const std::string& path, const std::string& bytes);
RawGeometry read_off(const std::string& path, const std::string& bytes);

std::string write_ply(const Cloud& cloud, PlyEncoding encoding, bool as_float);
std::string write_xyz(const Cloud& cloud);
std::string write_off(const Cloud& cloud);

[[noreturn]] inline void fail_at_line(const std::string& path, std::size_t line, const std::string& what) {
  throw InputError(fmt::format("{}:{}: {}", path, line, what));
}
[[noreturn]] inline void fail_at_byte(const std::string& path, std::size_t byte, const std::string& what) {
  throw InputError(fmt::format("{}: byte {}: {}", path, byte, what));
}

/// Parses a whole token as a double (locale-independent); false if it is not a number.
inline bool parse_double(std::string_view token, double& out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto res = std::from_chars(token.data(), token.data() + token.size(), out);
  return res.ec == std::errc() && res.ptr == token.data() + token.size();
}
template <class Int>
bool parse_int(std::string_view token, Int& out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto res = std::from_chars(token.data(), token.data() + token.size(), out);
  return res.ec == std::errc() && res.ptr == token.data() + token.size();
}

/// Splits a line into whitespace-separated tokens (views into the line).
inline void split(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
}

/// Iterates over lines (without the newline; '\r' stripped), counting them from 1.
class LineReader {
 public:
  explicit LineReader(std::string_view text, std::size_t pos = 0, std::size_t line = 0)
      : text_(text), pos_(pos), line_(line) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++line_;
    return true;
  }
  std::size_t line() const { return line_; }
  std::size_t position() const { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_;
  std::size_t line_;
};

inline void check_finite(const std::string& path, std::size_t line, const Vec3& p, const char* what) {
  if (!p.allFinite()) fail_at_line(path, line, std::string("non-finite ") + what + " (NaN or Inf)");
}

/// Fan-triangulates a polygon (indices are checked later by check_triangles; negative ones wrap to huge).
inline void add_polygon(const std::vector<std::int64_t>& polygon, std::vector<std::array<Index, 3>>& triangles) {
  auto idx = [](std::int64_t v) { return v < 0 || v > static_cast<std::int64_t>(0xFFFFFFFEll) ? Index(0xFFFFFFFFu) : Index(v); };
  for (std::size_t i = 2; i < polygon.size(); ++i)
    triangles.push_back({idx(polygon[0]), idx(polygon[i - 1]), idx(polygon[i])});
}

/// Every face index must name a vertex.
inline void check_triangles(const std::string& path, const RawGeometry& g) {
  for (std::size_t t = 0; t < g.triangles.size(); ++t)
    for (const Index v : g.triangles[t])
      if (v >= g.vertices.size())
        throw InputError(fmt::format("{}: a face refers to a vertex that does not exist (index {}, {} vertices)", path,
                                     v == 0xFFFFFFFFu ? std::string("out of range") : std::to_string(v),
                                     g.vertices.size()));
}

constexpr std::size_t kMaxPoints = 0xFFFFFFFFull;

}  // namespace pcsd::io::detail
