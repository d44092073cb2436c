#include "pcsd/pipeline/tiled.hpp"

#include "pcsd/core/error.hpp"
#include "pcsd/core/geometry.hpp"
#include "pcsd/core/summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace pcsd {

Points denoise_tiled(const Denoiser& denoiser, const Cloud& cloud, const RunContext& context, const TileSettings& tiles) {
  if (!(tiles.size > 0.0) || !std::isfinite(tiles.size)) throw ConfigError("tile size: must be a positive number");
  if (!(tiles.halo >= 0.0) || !std::isfinite(tiles.halo)) throw ConfigError("tile halo: must be a number ≥ 0");
  PCSD_CHECK(tiles.ranks >= 1 && tiles.rank >= 0 && tiles.rank < tiles.ranks, "tile rank out of range");
  RunContext ctx = context;
  std::string why;
  double reach;
  {
    StageTimer timer(context.summary, "tiles.prepare");  // the whole-cloud figures: every rank measures them
    reach = denoiser.prepare_tiles(cloud, ctx, why);
  }
  if (reach < 0.0) throw ConfigError("tiled run: " + why);
  const double halo = tiles.halo > 0.0 ? tiles.halo : reach;
  ctx.summary = nullptr;  // the tiles' own figures would overwrite each other
  ctx.on_stage = nullptr;
  ctx.on_progress = nullptr;

  using Cell = std::array<long long, 3>;
  const BoundingBox box = BoundingBox::of(cloud.points);
  constexpr double kMaxCells = 1e6;  // per axis, and halo cells per side: beyond it the cell indices overflow
  if (!box.empty() && (box.largest_side() / tiles.size > kMaxCells || halo / tiles.size > kMaxCells))
    throw ConfigError(fmt::format("tile size: {} is too small for this cloud (largest side {}, halo {})", tiles.size,
                                  box.largest_side(), halo));
  auto cell_of = [&](const Vec3& p) {
    Cell c;
    for (int d = 0; d < 3; ++d) c[static_cast<std::size_t>(d)] = static_cast<long long>(std::floor((p[d] - box.min[d]) / tiles.size));
    return c;
  };
  std::map<Cell, std::vector<Index>> owned;
  for (std::size_t i = 0; i < cloud.size(); ++i) owned[cell_of(cloud.points[i])].push_back(static_cast<Index>(i));
  const long long around = static_cast<long long>(std::ceil(halo / tiles.size));

  // Every point within the halo of a tile's box; in the cloud's order, so that ties between equally
  // near points break as in the untiled run.
  auto gather = [&](const Cell& cell, std::vector<Index>& members) {
    Vec3 lo, hi;
    for (int d = 0; d < 3; ++d) {
      lo[d] = box.min[d] + static_cast<double>(cell[static_cast<std::size_t>(d)]) * tiles.size - halo;
      hi[d] = box.min[d] + static_cast<double>(cell[static_cast<std::size_t>(d)] + 1) * tiles.size + halo;
    }
    members.clear();
    auto take = [&](const std::vector<Index>& points) {
      for (const Index i : points) {
        const Vec3& p = cloud.points[i];
        if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) members.push_back(i);
      }
    };
    if (static_cast<double>(2 * around + 1) * (2 * around + 1) * (2 * around + 1) >= static_cast<double>(owned.size())) {
      for (const auto& entry : owned) take(entry.second);
    } else {
      Cell c;
      for (c[0] = cell[0] - around; c[0] <= cell[0] + around; ++c[0])
        for (c[1] = cell[1] - around; c[1] <= cell[1] + around; ++c[1])
          for (c[2] = cell[2] - around; c[2] <= cell[2] + around; ++c[2])
            if (const auto it = owned.find(c); it != owned.end()) take(it->second);
    }
    std::sort(members.begin(), members.end());
  };

  // Which rank runs which tile: largest first, each to the least loaded rank (ties: the lower rank).
  const int ranks = tiles.ranks;
  std::vector<int> assigned(owned.size(), 0);
  std::vector<Index> members;
  if (ranks > 1) {
    std::vector<std::pair<std::size_t, std::size_t>> sizes;  // (points run, tile), largest first
    std::size_t t = 0;
    for (const auto& entry : owned) {
      gather(entry.first, members);
      sizes.push_back({members.size(), t++});
    }
    std::sort(sizes.begin(), sizes.end(), [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
    std::vector<std::size_t> load(static_cast<std::size_t>(ranks), 0);
    for (const auto& [points, tile] : sizes) {
      const auto least = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
      assigned[tile] = static_cast<int>(least);
      load[least] += points;
    }
  }

  Points out = cloud.points;
  if (tiles.computed) tiles.computed->assign(cloud.size(), 0);
  const auto mine = static_cast<std::size_t>(std::count(assigned.begin(), assigned.end(), tiles.rank));
  std::size_t processed = 0, done = 0, t = 0;
  StageTimer timer(context.summary, "tiles.run");
  for (const auto& [cell, own] : owned) {
    if (assigned[t++] != tiles.rank) continue;
    gather(cell, members);
    Cloud tile;
    tile.points.reserve(members.size());
    for (const Index i : members) {
      tile.points.push_back(cloud.points[i]);
      if (cloud.has_normals()) tile.normals.push_back(cloud.normals[i]);
    }
    const Points result = denoiser.denoise(tile, ctx);
    PCSD_CHECK(result.size() == tile.size(), "a tiled method must return one point per input point");
    for (const Index i : own) {
      out[i] = result[static_cast<std::size_t>(std::lower_bound(members.begin(), members.end(), i) - members.begin())];
      if (tiles.computed) (*tiles.computed)[i] = 1;
    }
    processed += members.size();
    if (context.on_progress) context.on_progress("tiles", ++done, mine);
  }
  if (context.summary) {
    context.summary->set("tiles", static_cast<long long>(owned.size()));
    if (ranks > 1) context.summary->set("tiles_this_rank", static_cast<long long>(mine));
    context.summary->set("tile.size", tiles.size);
    context.summary->set("tile.halo", halo);
    context.summary->set("tile.points_processed", static_cast<long long>(processed));
    if (ctx.spacing > 0.0) context.summary->set("spacing", ctx.spacing);
    if (ctx.subset_spacing > 0.0) context.summary->set("thin.spacing", ctx.subset_spacing);
  }
  return out;
}

}  // namespace pcsd
