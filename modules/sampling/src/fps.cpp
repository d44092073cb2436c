#include "pcsd/sampling/fps.hpp"

#include "pcsd/core/error.hpp"
#include "pcsd/core/random.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>

namespace pcsd {
namespace {

/// FPS over `members` (ascending point indices: one block, or the whole cloud), starting at `start`,
/// appending to `seeds`. In coverage mode only the block's own seeds count towards its points' coverage,
/// so a block's seeds depend on nothing outside it but the points within r0 of it. `slot` maps a point to
/// its place in `members` (−1 elsewhere) and is left all −1.
void sample(const SeedState& state, const FarthestPointSampler::Params& params, const std::vector<Index>& members,
            Index start, std::vector<int>& slot, std::vector<Index>& seeds) {
  const Points& pts = state.points;
  const std::size_t m = members.size();
  for (std::size_t k = 0; k < m; ++k) slot[members[k]] = static_cast<int>(k);
  const bool by_count = params.count > 0;
  const std::size_t wanted = by_count ? std::min<std::size_t>(static_cast<std::size_t>(params.count), m) : m;
  const std::size_t first = seeds.size();

  // Coverage targets: min(coverage, points within r0), so isolated points do not demand seeds forever.
  std::vector<int> target, covered(m, 0);
  std::size_t short_of_target = 0;
  std::vector<Neighbor> nn;
  if (!by_count) {
    target.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
      target[k] = std::min<int>(params.coverage, static_cast<int>(state.tree.count(pts[members[k]], state.patch_radius)));
      short_of_target += target[k] > 0 ? 1 : 0;
    }
  }

  // Distance of every member to its nearest seed, with a lazy max-heap (ties: lower index first). A new
  // seed only changes points closer to it than the current maximum, found by one radius query.
  std::vector<double> dist(m, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  auto lower = [](const Entry& a, const Entry& b) { return a.first < b.first || (a.first == b.first && a.second > b.second); };
  std::priority_queue<Entry, std::vector<Entry>, decltype(lower)> heap(lower);

  int s = slot[start];
  double radius = std::numeric_limits<double>::infinity();
  for (;;) {
    seeds.push_back(members[static_cast<std::size_t>(s)]);
    dist[static_cast<std::size_t>(s)] = 0.0;
    const Vec3& x = pts[members[static_cast<std::size_t>(s)]];
    if (std::isinf(radius)) {
      for (std::size_t k = 0; k < m; ++k) {
        dist[k] = (pts[members[k]] - x).norm();
        heap.push({dist[k], static_cast<int>(k)});
      }
    } else {
      state.tree.radius(x, radius, nn);
      for (const Neighbor& q : nn) {
        const int k = slot[q.index];
        const double d = std::sqrt(q.dist2);
        if (k >= 0 && d < dist[static_cast<std::size_t>(k)]) {
          dist[static_cast<std::size_t>(k)] = d;
          heap.push({d, k});
        }
      }
    }
    if (!by_count) {
      state.tree.radius(x, state.patch_radius, nn);
      for (const Neighbor& q : nn) {
        const int k = slot[q.index];
        if (k >= 0 && ++covered[static_cast<std::size_t>(k)] == target[static_cast<std::size_t>(k)]) --short_of_target;
      }
      if (short_of_target == 0) break;
    }
    if (seeds.size() - first >= wanted) break;
    // Next seed: the farthest point (skipping stale entries and, in coverage mode, points already covered
    // enough: coverage never decreases, so they can be dropped for good). Until every point lies in one
    // patch this is plain FPS; after that, FPS over the points still short of their coverage.
    auto stale = [&](const Entry& e) {
      const auto k = static_cast<std::size_t>(e.second);
      return e.first != dist[k] || (!by_count && covered[k] >= target[k]);
    };
    while (!heap.empty() && stale(heap.top())) heap.pop();
    if (heap.empty() || heap.top().first <= 0.0) break;  // every point is a seed
    s = heap.top().second;
    radius = heap.top().first;
  }
  // A point that is itself a seed but still short of its coverage, among neighbours that are all
  // covered enough, never becomes a candidate above: seed its neighbours, farthest from the seeds first.
  if (!by_count && short_of_target > 0) {
    std::vector<Neighbor> around;
    for (std::size_t k = 0; k < m; ++k) {
      if (covered[k] >= target[k]) continue;
      state.tree.radius(pts[members[k]], state.patch_radius, around);
      around.erase(std::remove_if(around.begin(), around.end(), [&](const Neighbor& q) { return slot[q.index] < 0; }),
                   around.end());
      auto d = [&](const Neighbor& q) { return dist[static_cast<std::size_t>(slot[q.index])]; };
      std::sort(around.begin(), around.end(), [&](const Neighbor& a, const Neighbor& b) {
        return d(a) > d(b) || (d(a) == d(b) && a.index < b.index);
      });
      for (const Neighbor& q : around) {
        if (covered[k] >= target[k]) break;
        if (d(q) == 0.0) continue;  // already a seed
        seeds.push_back(q.index);
        dist[static_cast<std::size_t>(slot[q.index])] = 0.0;
        state.tree.radius(pts[q.index], state.patch_radius, nn);
        for (const Neighbor& c : nn)
          if (slot[c.index] >= 0) ++covered[static_cast<std::size_t>(slot[c.index])];
      }
    }
  }
  for (const Index i : members) slot[i] = -1;
}

}  // namespace

std::vector<Index> FarthestPointSampler::next(const SeedState& state) const {
  const Points& pts = state.points;
  const std::size_t n = pts.size();
  if (!state.seeds.empty() || n == 0) return {};
  if (params_.block > 0.0 && params_.count > 0)
    throw ConfigError("sampling.block: blocks need coverage mode (sampling.count: 0), not a fixed count");
  std::vector<int> slot(n, -1);
  std::vector<Index> seeds, members;
  if (!(params_.block > 0.0)) {
    members.resize(n);
    for (std::size_t i = 0; i < n; ++i) members[i] = static_cast<Index>(i);
    sample(state, params_, members, static_cast<Index>(Rng(state.seed, 0xF95).below(n)), slot, seeds);
    return seeds;
  }
  // Blocks of a fixed grid, in the order of their cell coordinates; each block's start is its point of
  // smallest hash. Nothing depends on how the cloud is indexed or cut, so any tile holding a block and
  // r0 around it picks the same seeds in the same order (tiled runs).
  const double size = params_.block * state.patch_radius;
  using Key = std::array<long long, 3>;
  std::vector<std::pair<Key, Index>> cells(n);
  for (std::size_t i = 0; i < n; ++i) {
    Key key;
    for (int d = 0; d < 3; ++d) key[static_cast<std::size_t>(d)] = static_cast<long long>(std::floor(pts[i][d] / size));
    cells[i] = {key, static_cast<Index>(i)};
  }
  std::sort(cells.begin(), cells.end());
  for (std::size_t b = 0; b < n;) {
    std::size_t e = b;
    members.clear();
    Index start = cells[b].second;
    std::uint64_t best = point_hash(state.seed, pts[start]);
    for (; e < n && cells[e].first == cells[b].first; ++e) {
      const Index i = cells[e].second;
      members.push_back(i);
      const std::uint64_t h = point_hash(state.seed, pts[i]);
      if (h < best || (h == best && i < start)) best = h, start = i;
    }
    sample(state, params_, members, start, slot, seeds);
    b = e;
  }
  return seeds;
}

}  // namespace pcsd
