#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/parallel.hpp"
#include "pcsd/core/random.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include <algorithm>
#include <limits>

using namespace pcsd;

namespace {
std::vector<Neighbor> brute_knn(const Points& pts, const Vec3& q, std::size_t k) {
  std::vector<Neighbor> all;
  for (std::size_t i = 0; i < pts.size(); ++i) all.push_back({static_cast<Index>(i), (pts[i] - q).squaredNorm()});
  std::sort(all.begin(), all.end(), [](auto& a, auto& b) { return a.dist2 < b.dist2 || (a.dist2 == b.dist2 && a.index < b.index); });
  all.resize(std::min(k, all.size()));
  return all;
}

// The tree's distances and these are the same sums, but a build with FMA (-march=native contracts a*b+c)
// may round them differently: equal to rounding, not bit for bit. The order checks below stay exact.
Approx same_dist2(double d2) { return Approx(d2).epsilon(1e-13); }
}  // namespace

TEST_CASE("kd-tree queries (knn, radius, count) match brute force", "[kdtree]") {
  Rng rng(11);
  Points pts(2000);
  for (auto& p : pts) p = rng.uniform3();
  for (int i = 0; i < 50; ++i) pts.push_back(pts[static_cast<std::size_t>(i)]);  // exact duplicates
  const KdTree tree(pts);
  std::vector<Neighbor> got;
  for (int q = 0; q < 200; ++q) {
    const Vec3 query = q % 2 ? pts[rng.below(pts.size())] : rng.uniform3();
    for (std::size_t k : {1, 7, 40}) {
      tree.knn(query, k, got);
      const auto want = brute_knn(pts, query, k);
      REQUIRE(got.size() == want.size());
      for (std::size_t i = 0; i < k; ++i) CHECK(got[i].dist2 == same_dist2(want[i].dist2));
    }
    CHECK(tree.nearest(query).dist2 == same_dist2(brute_knn(pts, query, 1)[0].dist2));
    const double r = 0.02 + 0.1 * rng.uniform();
    tree.radius(query, r, got);
    std::vector<Neighbor> want;
    for (const auto& n : brute_knn(pts, query, pts.size()))
      if (n.dist2 <= r * r) want.push_back(n);
    REQUIRE(got.size() == want.size());
    CHECK(tree.count(query, r) == want.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      CHECK(got[i].index == want[i].index);  // same order: (distance, index)
      CHECK(got[i].dist2 == same_dist2(want[i].dist2));
    }
  }
  tree.knn(Vec3::Zero(), 10000, got);
  CHECK(got.size() == pts.size());
  CHECK(tree.count(Vec3::Zero(), 10.0) == pts.size());
  CHECK(tree.count(Vec3::Zero(), -1.0) == 0);
  // Patch-sized trees (answered by a scan): the nearest point, ties to the lower index.
  const Points small(pts.begin(), pts.begin() + 30);
  const KdTree small_tree(small);
  for (int q = 0; q < 50; ++q) {
    const Vec3 query = rng.uniform3();
    const Neighbor n = small_tree.nearest(query);
    CHECK(n.index == brute_knn(small, query, 1)[0].index);
    CHECK(n.dist2 == same_dist2(brute_knn(small, query, 1)[0].dist2));
  }
  const Points twins{Vec3(1, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0)};
  CHECK(KdTree(twins).nearest(Vec3(0, 0, 0.1)).index == 1);
}

TEST_CASE("median spacing is the square root of the area per point, skips duplicates, handles degenerate clouds", "[kdtree]") {
  const Points random = test::plane(20000, 1.0, 9);  // area 1: √(1/20000)
  const KdTree t0(random);
  CHECK(median_spacing(random, t0, 2) == Approx(std::sqrt(1.0 / 20000)).epsilon(0.1));
  Points grid;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) grid.emplace_back(0.1 * i, 0.1 * j, 0.0);
  Points doubled = grid;
  doubled.insert(doubled.end(), grid.begin(), grid.end());
  const KdTree t1(grid), t2(doubled);
  // √(area per point) of a square grid is its step; r₁₂·√(π/12) estimates it within a few percent.
  CHECK(median_spacing(grid, t1, 2) == Approx(0.1).epsilon(0.05));
  CHECK(median_spacing(doubled, t2, 2) == median_spacing(grid, t1, 2));
  const Points same(30, Vec3(1, 2, 3));
  const KdTree t3(same);
  CHECK(median_spacing(same, t3, 2) == 0.0);
  const Points one{Vec3(0, 0, 0)};
  const KdTree t4(one);
  CHECK(median_spacing(one, t4, 1) == 0.0);
}

TEST_CASE("principal frame finds the plane normal, right-handed", "[geometry]") {
  const Points p = test::plane(500, 1.0, 5);
  const Frame f = principal_frame(p);
  CHECK(std::abs(f.axes.col(2).z()) == Approx(1.0));
  CHECK(f.axes.determinant() == Approx(1.0));
  CHECK(f.eigenvalues(2) == Approx(0.0).margin(1e-12));
  CHECK(f.eigenvalues(0) >= f.eigenvalues(1));
}

TEST_CASE("implausible output points are restored from the input or dropped and counted", "[geometry]") {
  const Points input{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}, {0.5, 0.5, 0.5}};
  const BoundingBox box = BoundingBox::of(input);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Points wild{{0.1, 0, 0}, {nan, 0, 0}, {0, inf, 0}, {1.04, 1.04, -0.04}, {0.5, 0.5, 1.2}};
  Points out = wild;
  CHECK(restore_implausible(out, input, box, 0.05, true) == 3);
  CHECK(out[0] == wild[0]);  // inside: kept
  CHECK(out[1] == input[1]);
  CHECK(out[2] == input[2]);
  CHECK(out[3] == wild[3]);  // within the margin: kept
  CHECK(out[4] == input[4]);
  out = wild;
  CHECK(restore_implausible(out, input, box, 0.05, false) == 3);
  REQUIRE(out.size() == 2);
  CHECK((out[0] == wild[0] && out[1] == wild[3]));
  out = input;
  CHECK(restore_implausible(out, input, box, 0.0, true) == 0);
}

TEST_CASE("parallel_for gives the same result for any thread count and reports the lowest error", "[parallel]") {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<double> out(1000);
    parallel_for(out.size(), threads, [&](std::size_t i) { out[i] = std::sqrt(static_cast<double>(i)); }, 7);
    for (std::size_t i = 0; i < out.size(); ++i) REQUIRE(out[i] == std::sqrt(static_cast<double>(i)));
    try {
      parallel_for(100, threads, [&](std::size_t i) {
        if (i % 30 == 29) throw std::runtime_error("fail " + std::to_string(i));
      });
      FAIL("expected an exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "fail 29");
    }
    // After a failure no new chunk starts: a cancelled run does not finish its work first. The other
    // items take 200 µs each, so that the throw's unwinding (slow the first time, and the thread may be
    // descheduled under a loaded ctest -j) is short against them: with instant items, another thread
    // once ran all 100 000 before the failure was recorded. Without the cancellation this takes 10 s
    // at 2 threads and runs all 100 000.
    std::atomic<std::size_t> ran{0};
    CHECK_THROWS(parallel_for(100000, threads, [&](std::size_t i) {
      ++ran;
      if (i == 10) throw std::runtime_error("stop");
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }));
    CHECK(ran.load() < 5000);
  }
}

TEST_CASE("the random generator is reproducible and normal", "[random]") {
  Rng a(42), b(42), c(43);
  CHECK(a.next() == b.next());
  CHECK(a.next() != c.next());
  Rng r(7);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x, sum2 += x * x;
  }
  CHECK(sum / n == Approx(0.0).margin(0.01));
  CHECK(sum2 / n == Approx(1.0).epsilon(0.01));
  for (int i = 0; i < 1000; ++i) {
    const double u = r.uniform();
    REQUIRE((u >= 0.0 && u < 1.0));
    REQUIRE(r.below(7) < 7);
  }
}
