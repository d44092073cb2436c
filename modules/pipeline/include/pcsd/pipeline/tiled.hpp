#pragma once
/// Tiled runs: the cloud is cut into cubic tiles; each tile is denoised together with a halo of the points
/// around it, wide enough that its own points see the same neighbourhoods as in one run over the whole
/// cloud, and only its own points are kept. The method must report its reach (Denoiser::prepare_tiles):
/// for pcsd the seeding must be tile-invariant (sampling.block > 0), and then the tiled output equals the
/// untiled one with the same config.
#include "pcsd/core/denoiser.hpp"

#include <vector>

namespace pcsd {

struct TileSettings {
  double size = 0.0;  ///< tile side, model units (> 0)
  double halo = 0.0;  ///< halo width, model units; 0 = the method's reach
  /// Runs split over processes (MPI ranks): each runs the tiles assigned to `rank` of `ranks`, balanced by
  /// the points they run (largest first, each to the least loaded rank). Points of other ranks' tiles come
  /// back as their input, and `computed` (if given) marks this rank's points with 1.
  int rank = 0;
  int ranks = 1;
  std::vector<char>* computed = nullptr;
};

/// Denoises `cloud` tile by tile (σ must be in `context`). Records `tiles`, `tile.size`, `tile.halo` and
/// `tile.points_processed` (points run, halos included) in the summary. Throws ConfigError when the
/// method cannot run tiled.
Points denoise_tiled(const Denoiser& denoiser, const Cloud& cloud, const RunContext& context, const TileSettings& tiles);

}  // namespace pcsd
