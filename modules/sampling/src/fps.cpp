#include "pcsd/sampling/fps.hpp"

#include "pcsd/core/random.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace pcsd {

std::vector<Index> FarthestPointSampler::next(const SeedState& state) const {
  const Points& pts = state.points;
  const std::size_t n = pts.size();
  if (!state.seeds.empty() || n == 0) return {};
  const bool by_count = params_.count > 0;
  const std::size_t wanted = by_count ? std::min<std::size_t>(static_cast<std::size_t>(params_.count), n) : n;

  // Coverage targets: min(coverage, points within r0), so isolated points do not demand seeds forever.
  std::vector<int> target, covered(n, 0);
  std::size_t short_of_target = 0;
  std::vector<Neighbor> nn;
  if (!by_count) {
    target.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      target[i] = std::min<int>(params_.coverage, static_cast<int>(state.tree.count(pts[i], state.patch_radius)));
      short_of_target += target[i] > 0 ? 1 : 0;
    }
  }

  // Distance of every point to its nearest seed, with a lazy max-heap (ties: lower index first). A new
  // seed only changes points closer to it than the current maximum, found by one radius query.
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, Index>;
  auto lower = [](const Entry& a, const Entry& b) { return a.first < b.first || (a.first == b.first && a.second > b.second); };
  std::priority_queue<Entry, std::vector<Entry>, decltype(lower)> heap(lower);

  std::vector<Index> seeds;
  Index s = static_cast<Index>(Rng(state.seed, 0xF95).below(n));
  double radius = std::numeric_limits<double>::infinity();
  for (;;) {
    seeds.push_back(s);
    dist[s] = 0.0;
    if (std::isinf(radius)) {
      for (std::size_t i = 0; i < n; ++i) {
        dist[i] = (pts[i] - pts[s]).norm();
        heap.push({dist[i], static_cast<Index>(i)});
      }
    } else {
      state.tree.radius(pts[s], radius, nn);
      for (const Neighbor& q : nn) {
        const double d = std::sqrt(q.dist2);
        if (d < dist[q.index]) {
          dist[q.index] = d;
          heap.push({d, q.index});
        }
      }
    }
    if (!by_count) {
      state.tree.radius(pts[s], state.patch_radius, nn);
      for (const Neighbor& q : nn)
        if (++covered[q.index] == target[q.index]) --short_of_target;
      if (short_of_target == 0) break;
    }
    if (seeds.size() >= wanted) break;
    // Next seed: the farthest point (skipping stale entries and, in coverage mode, points already covered
    // enough: coverage never decreases, so they can be dropped for good). Until every point lies in one
    // patch this is plain FPS; after that, FPS over the points still short of their coverage.
    while (!heap.empty() && (heap.top().first != dist[heap.top().second] ||
                             (!by_count && covered[heap.top().second] >= target[heap.top().second])))
      heap.pop();
    if (heap.empty() || heap.top().first <= 0.0) break;  // every point is a seed
    s = heap.top().second;
    radius = heap.top().first;
  }
  // A point that is itself a seed but still short of its coverage, among neighbours that are all
  // covered enough, never becomes a candidate above: seed its neighbours, farthest from the seeds first.
  if (!by_count && short_of_target > 0) {
    std::vector<Neighbor> around;
    for (std::size_t i = 0; i < n; ++i) {
      if (covered[i] >= target[i]) continue;
      state.tree.radius(pts[i], state.patch_radius, around);
      std::sort(around.begin(), around.end(), [&](const Neighbor& a, const Neighbor& b) {
        return dist[a.index] > dist[b.index] || (dist[a.index] == dist[b.index] && a.index < b.index);
      });
      for (const Neighbor& q : around) {
        if (covered[i] >= target[i]) break;
        if (dist[q.index] == 0.0) continue;  // already a seed
        seeds.push_back(q.index);
        dist[q.index] = 0.0;
        state.tree.radius(pts[q.index], state.patch_radius, nn);
        for (const Neighbor& c : nn) ++covered[c.index];
      }
    }
  }
  return seeds;
}

}  // namespace pcsd
