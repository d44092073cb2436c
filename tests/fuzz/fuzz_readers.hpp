#pragma once
// One libFuzzer entry point per file format: the reader must either return geometry that meets its
// contract (finite vertices, normals for all or none, faces naming existing vertices) or throw
// InputError. Any other exception, a crash or a sanitizer report is a bug.
#include "io_internal.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>

namespace pcsd::fuzz {

using Reader = io::detail::RawGeometry (*)(const std::string&, const std::string&);

inline int read_one(Reader read, const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const io::detail::RawGeometry g = read("fuzz-input", bytes);
    for (const Vec3& v : g.vertices)
      if (!v.allFinite()) std::abort();
    if (!g.normals.empty() && g.normals.size() != g.vertices.size()) std::abort();
    for (const auto& t : g.triangles)
      for (const Index v : t)
        if (v >= g.vertices.size()) std::abort();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace pcsd::fuzz
