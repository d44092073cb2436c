#include "pcsd/sampling/ess.hpp"

#include "pcsd/core/geometry.hpp"
#include "pcsd/sampling/fps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcsd {

std::vector<Index> EffectiveSampleSizeSampler::next(const SeedState& state) const {
  const Points& pts = state.points;
  const std::size_t n = pts.size();
  if (n == 0 || state.seeds.size() >= n) return {};
  if (params_.count > 0 && state.seeds.size() >= static_cast<std::size_t>(params_.count)) return {};
  std::size_t batch = static_cast<std::size_t>(params_.batch);
  if (params_.count > 0) batch = std::min(batch, static_cast<std::size_t>(params_.count) - state.seeds.size());

  if (state.seeds.empty()) {  // no estimator weights yet: start spread out
    FarthestPointSampler::Params fps;
    fps.count = static_cast<int>(batch);
    return FarthestPointSampler(fps).next(state);
  }
  std::vector<double> neff(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (state.weight_sq_sum[i] > 0.0) neff[i] = state.weight_sum[i] * state.weight_sum[i] / state.weight_sq_sum[i];
  // Candidates: points short of the target that are not seeds already (seeding one twice adds nothing).
  std::vector<char> is_seed(n, 0);
  for (const Index s : state.seeds) is_seed[s] = 1;
  std::vector<Index> candidates;
  for (std::size_t i = 0; i < n; ++i)
    if (neff[i] < params_.target && !is_seed[i]) candidates.push_back(static_cast<Index>(i));
  if (candidates.empty()) return {};

  const double med = median(neff);
  Points covered;
  for (std::size_t i = 0; i < n; ++i)
    if (neff[i] >= med && neff[i] > 0.0) covered.push_back(pts[i]);
  // Distance of each candidate to the well-covered set C.
  std::vector<double> dist(candidates.size(), std::numeric_limits<double>::infinity());
  if (!covered.empty()) {
    const KdTree tree(covered);
    std::vector<Neighbor> nn;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      tree.knn(pts[candidates[c]], 1, nn);
      dist[c] = std::sqrt(nn[0].dist2);
    }
  }
  // Farthest from C first; ties (e.g. all candidates inside C) go to the least covered, then the lowest
  // index. Each pick also repels the next ones, as in FPS, so a batch does not cluster.
  std::vector<Index> out;
  std::vector<char> taken(candidates.size(), 0);
  while (out.size() < batch) {
    std::size_t best = candidates.size();
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      if (taken[c]) continue;
      if (best == candidates.size() || dist[c] > dist[best] ||
          (dist[c] == dist[best] && neff[candidates[c]] < neff[candidates[best]]))
        best = c;
    }
    if (best == candidates.size()) break;
    taken[best] = 1;
    const Index s = candidates[best];
    out.push_back(s);
    for (std::size_t c = 0; c < candidates.size(); ++c)
      if (!taken[c]) dist[c] = std::min(dist[c], (pts[candidates[c]] - pts[s]).norm());
  }
  return out;
}

}  // namespace pcsd
