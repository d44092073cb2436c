#pragma once
/// Point-cloud and mesh files. The format is chosen by extension:
///   .ply          ASCII or binary (little/big endian), any scalar types; x,y,z required, nx,ny,nz kept when
///                 present, other properties skipped; faces (vertex_indices / vertex_index) for meshes
///   .xyz, .pwn    3 (x y z) or 6 (x y z nx ny nz) numbers per line, '#' comments
///   .off          OFF / COFF / NOFF / CNOFF: vertices (extra columns skipped) and polygon faces
/// Malformed input throws InputError naming the file and the line (text) or byte offset (binary).
/// Writers go through a temporary file in the target's folder and a rename, so an output file is either
/// complete or absent.
#include "pcsd/core/types.hpp"

#include <string>

namespace pcsd::io {

enum class PlyEncoding { ascii, binary_little_endian, binary_big_endian };

struct WriteOptions {
  PlyEncoding ply_encoding = PlyEncoding::binary_little_endian;
  bool ply_float = false;  ///< write float32 instead of float64 (PLY only)
};

/// The points (and normals, if the file has them) of any supported file, meshes included.
Cloud read_cloud(const std::string& path);
/// A mesh with at least one face (.off or .ply).
Mesh read_mesh(const std::string& path);

/// Writes a cloud (.ply, .xyz or .off) atomically.
void write_cloud(const std::string& path, const Cloud& cloud, const WriteOptions& options = {});
/// Writes text atomically (reports, resolved configs).
void write_text(const std::string& path, const std::string& text);

/// Fails early (InputError) when `path` could not be created: missing folder, not writable, unknown
/// extension for clouds. Call before long work.
void check_output_path(const std::string& path, bool cloud = true);

}  // namespace pcsd::io
