// OFF (Geomview): [ST][C][N][4][n]OFF header, counts, vertex lines, polygon lines; '#' comments.
#include "io_internal.hpp"

namespace pcsd::io::detail {
namespace {

/// Next non-empty line with comments removed, split into tokens.
bool next_tokens(LineReader& lines, std::vector<std::string_view>& tok) {
  std::string_view line;
  while (lines.next(line)) {
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    split(line, tok);
    if (!tok.empty()) return true;
  }
  return false;
}

}  // namespace

RawGeometry read_off(const std::string& path, const std::string& bytes) {
  LineReader lines(bytes);
  std::vector<std::string_view> tok;
  if (!next_tokens(lines, tok)) fail_at_line(path, 1, "empty OFF file");
  const std::string_view keyword = tok[0];
  const auto off = keyword.rfind("OFF");
  if (off == std::string_view::npos || off + 3 != keyword.size())
    fail_at_line(path, lines.line(), "not an OFF file (header '" + std::string(keyword) + "')");
  const std::string_view prefix = keyword.substr(0, off);
  if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
    fail_at_line(path, lines.line(), "only 3-D OFF files are supported (header '" + std::string(keyword) + "')");
  const bool has_normals = prefix.find('N') != std::string_view::npos;
  if (tok.size() > 1 && tok[1] == "BINARY") fail_at_line(path, lines.line(), "binary OFF is not supported");

  // The counts may follow the keyword on the same line.
  std::vector<std::string_view> counts(tok.begin() + 1, tok.end());
  if (counts.empty()) {
    if (!next_tokens(lines, tok)) fail_at_line(path, lines.line(), "missing vertex and face counts");
    counts = tok;
  }
  std::size_t nv = 0, nf = 0;
  if (counts.size() < 2 || !parse_int(counts[0], nv) || !parse_int(counts[1], nf))
    fail_at_line(path, lines.line(), "expected 'vertices faces edges' counts");
  const std::size_t remaining = bytes.size() - std::min(bytes.size(), lines.position());
  if (nv > kMaxPoints || nv > remaining / 6 + 1 || nf > remaining / 6 + 1)
    fail_at_line(path, lines.line(), fmt::format("counts ({} vertices, {} faces) do not fit in the {} bytes that follow", nv, nf, remaining));

  RawGeometry g;
  g.vertices.reserve(nv);
  if (has_normals) g.normals.reserve(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    if (!next_tokens(lines, tok))
      fail_at_line(path, lines.line(), fmt::format("unexpected end of file: vertex {} of {}", i + 1, nv));
    const std::size_t need = has_normals ? 6 : 3;
    if (tok.size() < need) fail_at_line(path, lines.line(), fmt::format("a vertex needs {} numbers, found {}", need, tok.size()));
    double v[6];
    for (std::size_t k = 0; k < need; ++k)
      if (!parse_double(tok[k], v[k])) fail_at_line(path, lines.line(), "'" + std::string(tok[k]) + "' is not a number");
    const Vec3 p(v[0], v[1], v[2]);
    check_finite(path, lines.line(), p, "vertex coordinate");
    g.vertices.push_back(p);
    if (has_normals) g.normals.emplace_back(v[3], v[4], v[5]);
  }
  std::vector<std::int64_t> polygon;
  for (std::size_t f = 0; f < nf; ++f) {
    if (!next_tokens(lines, tok))
      fail_at_line(path, lines.line(), fmt::format("unexpected end of file: face {} of {}", f + 1, nf));
    std::size_t k = 0;
    if (!parse_int(tok[0], k) || k < 3 || k > tok.size() - 1)  // not k + 1 > size: k = 2⁶⁴ − 1 wraps
      fail_at_line(path, lines.line(), "expected 'n i1 … in' with n ≥ 3 vertex indices");
    polygon.resize(k);
    for (std::size_t j = 0; j < k; ++j) {
      if (!parse_int(tok[j + 1], polygon[j]) || polygon[j] < 0 || static_cast<std::size_t>(polygon[j]) >= nv)
        fail_at_line(path, lines.line(), fmt::format("bad vertex index '{}' ({} vertices)", tok[j + 1], nv));
    }
    add_polygon(polygon, g.triangles);
  }
  return g;
}

std::string write_off(const Cloud& cloud) {
  std::string out = fmt::format("OFF\n{} 0 0\n", cloud.size());
  for (const Vec3& p : cloud.points) out += fmt::format("{} {} {}\n", p.x(), p.y(), p.z());
  return out;
}

}  // namespace pcsd::io::detail
