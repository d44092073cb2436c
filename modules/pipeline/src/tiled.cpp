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

TilePlan plan_tiles(const Denoiser& denoiser, const Cloud& cloud, const RunContext& context, const TileSettings& tiles) {
  if (!(tiles.size > 0.0) || !std::isfinite(tiles.size)) throw ConfigError("tile size: must be a positive number");
  if (!(tiles.halo >= 0.0) || !std::isfinite(tiles.halo)) throw ConfigError("tile halo: must be a number ≥ 0");
  PCSD_CHECK(tiles.ranks >= 1, "tile ranks out of range");
  StageTimer timer(context.summary, "tiles.prepare");
  RunContext ctx = context;
  std::string why;
  const double reach = denoiser.prepare_tiles(cloud, ctx, why);
  if (reach < 0.0) throw ConfigError("tiled run: " + why);
  TilePlan plan;
  plan.halo = tiles.halo > 0.0 ? tiles.halo : reach;
  plan.all.sigma = ctx.sigma, plan.all.spacing = ctx.spacing, plan.all.subset_spacing = ctx.subset_spacing;
  plan.all.cloud_points = ctx.cloud_points;
  const double halo = plan.halo;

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
  for (const auto& entry : owned) {
    plan.all.members.emplace_back();
    gather(entry.first, plan.all.members.back());
  }
  for (auto& entry : owned) plan.all.owned.push_back(std::move(entry.second));  // after every gather: it reads them

  // Which process runs which tile: largest first, each to the least loaded one (ties: the lower rank).
  const std::size_t count = plan.all.members.size();
  plan.rank.assign(count, 0);
  std::vector<std::size_t> order(count);
  for (std::size_t t = 0; t < count; ++t) order[t] = t;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return plan.all.members[a].size() > plan.all.members[b].size(); });
  std::vector<std::size_t> load(static_cast<std::size_t>(tiles.ranks), 0);
  for (const std::size_t t : order) {
    const auto least = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    plan.rank[t] = static_cast<int>(least);
    load[least] += plan.all.members[t].size();
  }
  if (context.summary) {
    context.summary->set("tiles", static_cast<long long>(count));
    context.summary->set("tile.size", tiles.size);
    context.summary->set("tile.halo", halo);
    if (ctx.spacing > 0.0) context.summary->set("spacing", ctx.spacing);
    if (ctx.subset_spacing > 0.0) context.summary->set("thin.spacing", ctx.subset_spacing);
  }
  return plan;
}

TileWork TilePlan::work(int r, std::vector<Index>* points) const {
  TileWork w = all;
  w.members.clear(), w.owned.clear();
  for (std::size_t t = 0; t < rank.size(); ++t)
    if (rank[t] == r) w.members.push_back(all.members[t]), w.owned.push_back(all.owned[t]);
  if (!points) return w;
  points->clear();
  for (const auto& m : w.members) points->insert(points->end(), m.begin(), m.end());
  std::sort(points->begin(), points->end());
  points->erase(std::unique(points->begin(), points->end()), points->end());
  // Ascending global indices map to ascending local ones, so each tile keeps the cloud's order.
  auto local = [&](std::vector<Index>& list) {
    for (Index& i : list) i = static_cast<Index>(std::lower_bound(points->begin(), points->end(), i) - points->begin());
  };
  for (auto& m : w.members) local(m);
  for (auto& o : w.owned) local(o);
  return w;
}

void run_tiles(const Denoiser& denoiser, const TileWork& work, const Cloud& points, const RunContext& context, Points& out) {
  PCSD_CHECK(work.members.size() == work.owned.size(), "a tile has members and owned points");
  PCSD_CHECK(out.size() == points.size(), "run_tiles: one output per point held");
  RunContext ctx = context;
  ctx.sigma = work.sigma, ctx.spacing = work.spacing, ctx.subset_spacing = work.subset_spacing;
  ctx.cloud_points = static_cast<std::size_t>(work.cloud_points);
  ctx.summary = nullptr;  // the tiles' own figures would overwrite each other
  ctx.on_stage = nullptr;
  ctx.on_progress = nullptr;
  StageTimer timer(context.summary, "tiles.run");
  std::size_t processed = 0;
  for (std::size_t t = 0; t < work.members.size(); ++t) {
    const std::vector<Index>& members = work.members[t];
    Cloud tile;
    tile.points.reserve(members.size());
    for (const Index i : members) {
      PCSD_CHECK(i < points.size(), "a tile's point index is out of range");
      tile.points.push_back(points.points[i]);
      if (points.has_normals()) tile.normals.push_back(points.normals[i]);
    }
    const Points result = denoiser.denoise(tile, ctx);
    PCSD_CHECK(result.size() == tile.size(), "a tiled method must return one point per input point");
    for (const Index i : work.owned[t]) {
      const auto at = std::lower_bound(members.begin(), members.end(), i);
      PCSD_CHECK(at != members.end() && *at == i, "a tile owns only its members");
      out[i] = result[static_cast<std::size_t>(at - members.begin())];
    }
    processed += members.size();
    if (context.on_progress) context.on_progress("tiles", t + 1, work.members.size());
  }
  if (context.summary) context.summary->set("tile.points_processed", static_cast<long long>(processed));
}

Points denoise_tiled(const Denoiser& denoiser, const Cloud& cloud, const RunContext& context, const TileSettings& tiles) {
  const TilePlan plan = plan_tiles(denoiser, cloud, context, tiles);
  Points out(cloud.size());
  run_tiles(denoiser, plan.all, cloud, context, out);
  return out;
}

}  // namespace pcsd
