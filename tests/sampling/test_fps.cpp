#include "pcsd/core/kdtree.hpp"
#include "pcsd/sampling/fps.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace pcsd;

namespace {
std::vector<Index> run_fps(const Points& p, const KdTree& tree, FarthestPointSampler::Params params, double r0,
                           std::uint64_t seed = 1) {
  const std::vector<Index> none;
  const std::vector<double> w(p.size(), 0.0);
  const SeedState state{p, tree, r0, none, w, w, seed, 2};
  return FarthestPointSampler(params).next(state);
}
double covering_radius(const Points& p, const std::vector<Index>& seeds, std::size_t k) {
  double worst = 0.0;
  for (const auto& x : p) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < k; ++i) best = std::min(best, (x - p[seeds[i]]).norm());
    worst = std::max(worst, best);
  }
  return worst;
}
}  // namespace

TEST_CASE("FPS: the covering radius decreases as seeds are added, seeds are distinct", "[sampling]") {
  const Points p = test::sphere(3000, 1.0, 3);
  const KdTree tree(p);
  FarthestPointSampler::Params params;
  params.count = 200;
  const auto seeds = run_fps(p, tree, params, 0.1);
  REQUIRE(seeds.size() == 200);
  CHECK(std::set<Index>(seeds.begin(), seeds.end()).size() == seeds.size());
  double previous = std::numeric_limits<double>::infinity();
  for (std::size_t k : {1, 5, 10, 25, 50, 100, 200}) {
    const double r = covering_radius(p, seeds, k);
    CHECK(r <= previous);
    previous = r;
  }
  // Gonzalez: FPS covers within twice the optimal radius; on a unit sphere 200 caps need radius ≥ ~0.14.
  CHECK(previous < 0.35);
  CHECK(run_fps(p, tree, params, 0.1, 1) == seeds);  // deterministic for a seed
  CHECK(run_fps(p, tree, params, 0.1, 2) != seeds);
}

TEST_CASE("FPS by coverage: every point lies in the requested number of patches", "[sampling]") {
  const Points p = test::cube(2000, 1.0, 4);
  const KdTree tree(p);
  for (int m : {1, 3}) {
    FarthestPointSampler::Params params;
    params.coverage = m;
    const double r0 = 0.12;
    const auto seeds = run_fps(p, tree, params, r0);
    CHECK(std::set<Index>(seeds.begin(), seeds.end()).size() == seeds.size());
    std::vector<int> cover(p.size(), 0);
    std::vector<Neighbor> nn;
    for (const Index s : seeds) {
      tree.radius(p[s], r0, nn);
      for (const auto& q : nn) ++cover[q.index];
    }
    double patch_points = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      tree.radius(p[i], r0, nn);
      patch_points += static_cast<double>(nn.size()) / static_cast<double>(p.size());
      REQUIRE(cover[i] >= std::min<int>(m, static_cast<int>(nn.size())));
    }
    // At least m·n / (points per patch) seeds are needed. Until every point is covered once, FPS seeds are
    // ≥ r0 apart (a packing: ≤ 4× that minimum); later ones go only where coverage is short.
    const double minimum = m * static_cast<double>(p.size()) / patch_points;
    CHECK(seeds.size() <= (m == 1 ? 4.0 : 2.0) * minimum);
  }
}

TEST_CASE("FPS by blocks: every point is covered, and a block's seeds do not depend on points far from it", "[sampling]") {
  const Points p = test::plane(4000, 2.0, 5);
  const KdTree tree(p);
  FarthestPointSampler::Params params;
  params.block = 4.0;
  const double r0 = 0.08;
  const auto seeds = run_fps(p, tree, params, r0);
  std::vector<int> cover(p.size(), 0);
  std::vector<Neighbor> nn;
  for (const Index s : seeds) {
    tree.radius(p[s], r0, nn);
    for (const auto& q : nn) ++cover[q.index];
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    tree.radius(p[i], r0, nn);
    REQUIRE(cover[i] >= std::min<int>(3, static_cast<int>(nn.size())));
  }
  // Keep the points with x < 0.4 (in the cloud's order): the blocks with x < 0.32 − r0 lie whole, with r0
  // around them, inside the part, and must get the same seeds in the same order.
  Points part;
  std::vector<Index> original;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i].x() < 0.4) part.push_back(p[i]), original.push_back(static_cast<Index>(i));
  const KdTree part_tree(part);
  const double block = params.block * r0;
  auto inside = [&](const Vec3& x) { return std::floor(x.x() / block) * block + block + r0 < 0.4; };
  std::vector<Index> expected, got;
  for (const Index s : seeds)
    if (inside(p[s])) expected.push_back(s);
  for (const Index s : run_fps(part, part_tree, params, r0))
    if (inside(part[s])) got.push_back(original[s]);
  REQUIRE(expected.size() > 20);
  CHECK(got == expected);
}
