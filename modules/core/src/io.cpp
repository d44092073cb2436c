#include "pcsd/core/io.hpp"

#include "io_internal.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace pcsd::io {
namespace {

enum class Format { ply, xyz, off };

std::string extension_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

Format format_of(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext == ".ply") return Format::ply;
  if (ext == ".xyz" || ext == ".pwn") return Format::xyz;
  if (ext == ".off") return Format::off;
  throw InputError(path + ": unknown file extension '" + ext + "' (supported: .ply, .xyz, .pwn, .off)");
}

std::string read_bytes(const std::string& path) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": cannot open: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");
  // A regular file is read into a string of its size: through a string stream, the growing buffer and
  // its copy held up to 3x the file (a 240 MB cloud peaked at 890 MB while being read).
  std::string bytes;
  if (S_ISREG(st.st_mode) && st.st_size > 0) {
    bytes.resize(static_cast<std::size_t>(st.st_size));
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<std::size_t>(in.gcount()));  // a file that shrank since stat()
  }
  if (in.good() && in.peek() != std::char_traits<char>::eof()) {  // not a regular file, or one that grew
    std::ostringstream rest;
    rest << in.rdbuf();
    bytes += rest.str();
  }
  if (in.bad()) throw InputError(path + ": read error");
  if (bytes.empty()) throw InputError(path + ": empty file");
  return bytes;
}

detail::RawGeometry read_any(const std::string& path) {
  const Format f = format_of(path);
  const std::string bytes = read_bytes(path);
  switch (f) {
    case Format::ply: return detail::read_ply(path, bytes);
    case Format::xyz: return detail::read_xyz(path, bytes);
    case Format::off: return detail::read_off(path, bytes);
  }
  return {};
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

Cloud read_cloud(const std::string& path) {
  detail::RawGeometry g = read_any(path);
  if (g.vertices.empty()) throw InputError(path + ": no points in the file");
  return Cloud{std::move(g.vertices), std::move(g.normals)};
}

Mesh read_mesh(const std::string& path) {
  detail::RawGeometry g = read_any(path);
  if (g.triangles.empty()) throw InputError(path + ": has no faces; a reference surface must be a mesh (.off or .ply with faces)");
  return Mesh{std::move(g.vertices), std::move(g.triangles)};
}

void check_output_path(const std::string& path, bool cloud) {
  if (path.empty()) throw InputError("output path is empty");
  if (cloud) format_of(path);
  const std::string folder = folder_of(path);
  struct stat st{};
  if (::stat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw InputError(path + ": cannot write: folder '" + folder + "' does not exist");
  if (::access(folder.c_str(), W_OK) != 0) throw InputError(path + ": cannot write: folder '" + folder + "' is not writable");
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw InputError(path + ": cannot write: is a directory");
}

void write_text(const std::string& path, const std::string& text) {
  check_output_path(path, false);
  // Same folder as the target, so rename() is atomic; unique per process.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot create temporary file '" + tmp + "'");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw InputError(path + ": write failed (disk full?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot move the finished file into place: " + why);
  }
}

void write_cloud(const std::string& path, const Cloud& cloud, const WriteOptions& options) {
  const Format f = format_of(path);
  PCSD_CHECK(!cloud.has_normals() || cloud.normals.size() == cloud.points.size(), "normals must match points");
  switch (f) {
    case Format::ply: return write_text(path, detail::write_ply(cloud, options.ply_encoding, options.ply_float));
    case Format::xyz: return write_text(path, detail::write_xyz(cloud));
    case Format::off: return write_text(path, detail::write_off(cloud));
  }
}

}  // namespace pcsd::io
