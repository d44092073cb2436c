// XYZ / PWN: "x y z" or "x y z nx ny nz" per line; blank lines and '#' comments skipped.
#include "io_internal.hpp"

namespace pcsd::io::detail {

RawGeometry read_xyz(const std::string& path, const std::string& bytes) {
  RawGeometry g;
  LineReader lines(bytes);
  std::string_view line;
  std::vector<std::string_view> tok;
  std::size_t columns = 0;
  std::size_t first_line = 0;
  while (lines.next(line)) {
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    split(line, tok);
    if (tok.empty()) continue;
    const std::size_t ln = lines.line();
    if (columns == 0) {
      if (tok.size() != 3 && tok.size() != 6)
        fail_at_line(path, ln, fmt::format("expected 3 (x y z) or 6 (x y z nx ny nz) numbers, found {} fields", tok.size()));
      columns = tok.size();
      first_line = ln;
    } else if (tok.size() != columns) {
      fail_at_line(path, ln, fmt::format("expected {} numbers as on line {}, found {} fields", columns, first_line, tok.size()));
    }
    double v[6];
    for (std::size_t i = 0; i < columns; ++i)
      if (!parse_double(tok[i], v[i])) fail_at_line(path, ln, "'" + std::string(tok[i]) + "' is not a number");
    const Vec3 p(v[0], v[1], v[2]);
    check_finite(path, ln, p, "coordinate");
    if (g.vertices.size() >= kMaxPoints) fail_at_line(path, ln, "too many points");
    g.vertices.push_back(p);
    if (columns == 6) g.normals.emplace_back(v[3], v[4], v[5]);
  }
  if (g.vertices.empty()) fail_at_line(path, lines.line(), "no points in the file");
  return g;
}

std::string write_xyz(const Cloud& cloud) {
  std::string out;
  out.reserve(cloud.size() * (cloud.has_normals() ? 120 : 60));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3& p = cloud.points[i];
    out += fmt::format("{} {} {}", p.x(), p.y(), p.z());
    if (cloud.has_normals()) out += fmt::format(" {} {} {}", cloud.normals[i].x(), cloud.normals[i].y(), cloud.normals[i].z());
    out += '\n';
  }
  return out;
}

}  // namespace pcsd::io::detail
