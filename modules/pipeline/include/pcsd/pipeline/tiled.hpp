#pragma once
/// Tiled runs: the cloud is cut into cubic tiles; each tile is denoised together with a halo of the points
/// around it, wide enough that its own points see the same neighbourhoods as in one run over the whole
/// cloud, and only its own points are kept. The method must report its reach (Denoiser::prepare_tiles):
/// for pcsd the seeding must be tile-invariant (sampling.block > 0), and then the tiled output equals the
/// untiled one with the same config.
///
/// A run in several processes (apps/mpi.cpp) plans on the whole cloud in one of them (plan_tiles) and
/// hands each process only its work and the points that work reads (TilePlan::work); run_tiles runs it.
#include "pcsd/core/denoiser.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pcsd {

struct TileSettings {
  double size = 0.0;  ///< tile side, model units (> 0)
  double halo = 0.0;  ///< halo width, model units; 0 = the method's reach
  /// Processes the tiles are shared among, balanced by the points they run (largest first, each to the
  /// least loaded process).
  int ranks = 1;
  /// One-process runs: a folder for a temporary file that holds the cloud while the tiles run, so that only
  /// the tile being run is in memory (streamed from disk); empty = keep the cloud in memory.
  std::string spill;
};

/// One process's tiles: the whole cloud's figures every tile runs with (those prepare_tiles measures, and
/// σ), and per tile the indices of its points and halo (`members`, ascending) and of its own points
/// (`owned`) in the points the process holds.
struct TileWork {
  double sigma = 0.0, spacing = 0.0, subset_spacing = 0.0;
  std::uint64_t cloud_points = 0;
  std::vector<std::vector<Index>> members, owned;
};

/// A tiled run planned on the whole cloud.
struct TilePlan {
  double halo = 0.0;
  TileWork all;            ///< every tile, indexing the whole cloud
  std::vector<int> rank;   ///< the process that runs each tile
  /// The tiles of process `r`. With `points` given, it receives the ascending indices of the cloud's points
  /// those tiles read, and the work indexes that list; without it, the work indexes the whole cloud.
  TileWork work(int r, std::vector<Index>* points = nullptr) const;
};

/// Plans a tiled run of `cloud` (σ must be in `context`): measures the whole cloud's figures
/// (Denoiser::prepare_tiles), cuts the tiles and assigns them to `tiles.ranks` processes. Records
/// `tiles`, `tile.size`, `tile.halo` and the whole cloud's spacings in `context.summary`. Throws ConfigError
/// when the method cannot run tiled or the tile size does not suit the cloud.
TilePlan plan_tiles(const Denoiser& denoiser, const Cloud& cloud, const RunContext& context, const TileSettings& tiles);

/// Runs `work` on `points` (the points its indices refer to) with `context`'s threads, seed and callbacks
/// and the work's figures, and puts each owned point's output at its index in `out` (sized like `points`;
/// other entries are left alone). Records `tile.points_processed` (points run, halos included) in
/// `context.summary`.
void run_tiles(const Denoiser& denoiser, const TileWork& work, const Cloud& points, const RunContext& context, Points& out);
/// The points `indices` of `cloud` (with their normals, if it has them), in that order.
Cloud select_points(const Cloud& cloud, const std::vector<Index>& indices);
/// The same with the points of each tile (its `members`, ascending) given by `load`.
using TileLoader = std::function<Cloud(const std::vector<Index>& members)>;
void run_tiles(const Denoiser& denoiser, const TileWork& work, const TileLoader& load, const RunContext& context, Points& out);

/// A cloud held in a temporary file (created in `folder` and unlinked at once, so that nothing is left
/// behind, whatever stops the process) instead of in memory. Read errors and a full disk are InputErrors.
class SpilledCloud {
 public:
  SpilledCloud(const Cloud& cloud, const std::string& folder);
  ~SpilledCloud();
  SpilledCloud(const SpilledCloud&) = delete;
  SpilledCloud& operator=(const SpilledCloud&) = delete;
  std::size_t size() const { return size_; }
  /// The points `indices` (ascending), with their normals if the cloud had them.
  Cloud gather(const std::vector<Index>& indices) const;
  /// Points [begin, end) (not normals).
  Points read(std::size_t begin, std::size_t end) const;

 private:
  void read_at(std::size_t offset, std::size_t points, Points& into) const;
  int fd_ = -1;
  std::size_t size_ = 0;
  bool normals_ = false;
  std::string folder_;
};

/// Denoises `cloud` tile by tile in this process: plan_tiles, then run_tiles on every tile (in memory;
/// denoise() streams them from a SpilledCloud when `tiles.spill` names a folder).
Points denoise_tiled(const Denoiser& denoiser, const Cloud& cloud, const RunContext& context, const TileSettings& tiles);

}  // namespace pcsd
