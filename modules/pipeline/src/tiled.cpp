#include "pcsd/pipeline/tiled.hpp"

#include "pcsd/core/error.hpp"
#include "pcsd/core/geometry.hpp"
#include "pcsd/core/summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>

#include <unistd.h>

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
  TileWork w;  // the figures, without a copy of every tile's lists
  w.sigma = all.sigma, w.spacing = all.spacing, w.subset_spacing = all.subset_spacing, w.cloud_points = all.cloud_points;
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

Cloud select_points(const Cloud& cloud, const std::vector<Index>& indices) {
  Cloud out;
  out.points.reserve(indices.size());
  if (cloud.has_normals()) out.normals.reserve(indices.size());
  for (const Index i : indices) {
    PCSD_CHECK(i < cloud.size(), "a selected point index is out of range");
    out.points.push_back(cloud.points[i]);
    if (cloud.has_normals()) out.normals.push_back(cloud.normals[i]);
  }
  return out;
}

void run_tiles(const Denoiser& denoiser, const TileWork& work, const Cloud& points, const RunContext& context, Points& out) {
  PCSD_CHECK(out.size() == points.size(), "run_tiles: one output per point held");
  run_tiles(denoiser, work, [&points](const std::vector<Index>& members) { return select_points(points, members); },
            context, out);
}

void run_tiles(const Denoiser& denoiser, const TileWork& work, const TileLoader& load, const RunContext& context, Points& out) {
  PCSD_CHECK(work.members.size() == work.owned.size(), "a tile has members and owned points");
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
    const Cloud tile = load(members);
    PCSD_CHECK(tile.size() == members.size(), "a tile's loader returns its members");
    const Points result = denoiser.denoise(tile, ctx);
    PCSD_CHECK(result.size() == tile.size(), "a tiled method must return one point per input point");
    for (const Index i : work.owned[t]) {
      const auto at = std::lower_bound(members.begin(), members.end(), i);
      PCSD_CHECK(at != members.end() && *at == i && i < out.size(), "a tile owns only its members");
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

namespace {
// Points (and normals) go to and from the file in pieces of this many (1.5 MB), so no second copy of
// the cloud is ever held.
constexpr std::size_t kSpillPiece = std::size_t{1} << 16;
}  // namespace

SpilledCloud::SpilledCloud(const Cloud& cloud, const std::string& folder)
    : size_(cloud.size()), normals_(cloud.has_normals()), folder_(folder) {
  std::string path = (folder.empty() ? std::string(".") : folder) + "/pcsd-tiles-XXXXXX";
  fd_ = ::mkstemp(path.data());
  if (fd_ < 0) throw InputError(fmt::format("tile spill folder '{}': cannot create a file there ({})", folder, std::strerror(errno)));
  ::unlink(path.c_str());  // gone from the folder now; the space is freed when the descriptor closes
  auto write_all = [&](const Points& p) {
    for (std::size_t begin = 0; begin < p.size(); begin += kSpillPiece) {
      const char* bytes = reinterpret_cast<const char*>(p.data() + begin);
      std::size_t left = std::min(kSpillPiece, p.size() - begin) * sizeof(Vec3);
      while (left > 0) {
        const ssize_t n = ::write(fd_, bytes, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          const int e = errno;
          ::close(fd_);
          throw InputError(fmt::format("tile spill folder '{}': cannot write the cloud there ({})", folder, std::strerror(e)));
        }
        bytes += n, left -= static_cast<std::size_t>(n);
      }
    }
  };
  write_all(cloud.points);
  if (normals_) write_all(cloud.normals);
}

SpilledCloud::~SpilledCloud() {
  if (fd_ >= 0) ::close(fd_);
}

void SpilledCloud::read_at(std::size_t offset, std::size_t points, Points& into) const {
  into.resize(points);
  char* bytes = reinterpret_cast<char*>(into.data());
  std::size_t left = points * sizeof(Vec3);
  auto at = static_cast<off_t>(offset * sizeof(Vec3));
  while (left > 0) {
    const ssize_t n = ::pread(fd_, bytes, left, at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw InputError(fmt::format("tile spill folder '{}': cannot read the cloud back ({})", folder_,
                                   n < 0 ? std::strerror(errno) : "file truncated"));
    bytes += n, left -= static_cast<std::size_t>(n), at += n;
  }
}

Points SpilledCloud::read(std::size_t begin, std::size_t end) const {
  PCSD_CHECK(begin <= end && end <= size_, "spilled points out of range");
  Points out;
  read_at(begin, end - begin, out);
  return out;
}

Cloud SpilledCloud::gather(const std::vector<Index>& indices) const {
  Cloud out;
  out.points.reserve(indices.size());
  if (normals_) out.normals.reserve(indices.size());
  Points piece;
  // One pass over the pieces that hold any of the (ascending) indices.
  auto pick = [&](std::size_t offset, Points& into) {
    std::size_t k = 0;
    while (k < indices.size()) {
      PCSD_CHECK(indices[k] < size_, "a spilled point index is out of range");
      const std::size_t begin = indices[k] / kSpillPiece * kSpillPiece, end = std::min(size_, begin + kSpillPiece);
      read_at(offset + begin, end - begin, piece);
      for (; k < indices.size() && indices[k] < end; ++k) into.push_back(piece[indices[k] - begin]);
    }
  };
  pick(0, out.points);
  if (normals_) pick(size_, out.normals);
  return out;
}

}  // namespace pcsd
