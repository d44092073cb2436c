#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/local_fit.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

using namespace pcsd;

TEST_CASE("a kNN-quadric projection lands on the surface, and never beyond the cloud's support", "[core]") {
  SECTION("on a sphere, points off the surface project back onto it") {
    const Points pts = test::sphere(4000, 1.0, 3);
    const KdTree tree(pts);
    for (std::size_t i = 0; i < pts.size(); i += 97) {
      const Vec3 y = project_knn_quadric(pts, tree, 1.02 * pts[i], 16);
      CHECK(std::abs(y.norm() - 1.0) < 2e-3);
      CHECK((y - pts[i]).norm() < 0.01);
    }
  }
  SECTION("past a plane's rim the fit would carry the point along its extrapolation; the nearest point is used") {
    Points pts;  // the half plane z = 0, x ≥ 0, on a 0.02 grid
    for (int a = 0; a < 50; ++a)
      for (int b = -25; b <= 25; ++b) pts.emplace_back(0.02 * a, 0.02 * b, 0.0);
    const KdTree tree(pts);
    const Vec3 inside = project_knn_quadric(pts, tree, Vec3(0.5, 0.1, 0.01), 16);
    CHECK((inside - Vec3(0.5, 0.1, 0.0)).norm() < 1e-9);
    // The plane's foot, (−0.3, 0, 0), lies 0.3 from every point, far outside the 16 points' radius.
    const Vec3 outside = project_knn_quadric(pts, tree, Vec3(-0.3, 0.0, 0.01), 16);
    CHECK((outside - Vec3(0.0, 0.0, 0.0)).norm() < 1e-9);
  }
}

TEST_CASE("stray points move onto the surface; surface points, creases and corners stay", "[core]") {
  const double sigma = 0.002;
  // A cube of side 1 at σ = 0.002, smoothed as a denoiser's output would be: the corners and edges are
  // where a fit over 16 neighbours misses some of them by far more than σ.
  const Points surface = test::noisy(test::cube(6000, 1.0, 5), 0.3 * sigma, 6);
  Points cloud = surface;
  Rng rng(7);
  // Isolated points off the faces' middles (0.1 or more apart), out or in along the normal: 40 far from
  // the surface (0.15-0.25, over twice the 16 nearest points' radius there), 20 nearer (0.02-0.15).
  // Strays closer together hold each other's fits, and stay.
  std::vector<std::size_t> far, near;
  while (far.size() + near.size() < 60) {
    const bool f = far.size() < 40;
    const double u = 0.8 * (rng.uniform() - 0.5), v = 0.8 * (rng.uniform() - 0.5);
    const double off = (f ? 0.15 + 0.1 * rng.uniform() : 0.02 + 0.13 * rng.uniform()) * (rng.uniform() < 0.5 ? 1.0 : -1.0);
    const int face = static_cast<int>(rng.below(6)), axis = face / 2;
    const double w = (face % 2 ? 1.0 : -1.0) * (0.5 + off);
    const Vec3 x = axis == 0 ? Vec3(w, u, v) : axis == 1 ? Vec3(u, w, v) : Vec3(u, v, w);
    bool apart = true;
    for (std::size_t i = surface.size(); i < cloud.size(); ++i) apart = apart && (cloud[i] - x).norm() >= 0.1;
    if (!apart) continue;
    (f ? far : near).push_back(cloud.size());
    cloud.push_back(x);
  }
  Points one = cloud, two = cloud;
  const std::size_t moved = project_outliers(one, sigma, 6.0, 16, 1);
  CHECK(project_outliers(two, sigma, 6.0, 16, 2) == moved);
  CHECK(one == two);  // the thread count does not matter
  for (std::size_t i = 0; i < surface.size(); ++i) CHECK(one[i] == surface[i]);
  // Far strays land on the surface, 35-40 of the 40 within 5σ (nine cube seeds); the others land short, on a fit
  // that another stray bends, or stay where a fit through strays holds them. None ends farther away.
  std::size_t landed = 0;
  double before = 0.0, after = 0.0;
  for (const std::size_t i : far) {
    const double d0 = std::abs(test::cube_distance(cloud[i], 1.0)), d1 = std::abs(test::cube_distance(one[i], 1.0));
    landed += d1 < 5 * sigma;
    CHECK(d1 <= d0);
    before += d0, after += d1;
  }
  CHECK(landed >= 3 * far.size() / 4);
  CHECK(after < 0.15 * before);
  for (const std::size_t i : near)  // nearer ones stay, or move closer
    CHECK(std::abs(test::cube_distance(one[i], 1.0)) <= std::abs(test::cube_distance(cloud[i], 1.0)));
  CHECK(moved >= landed);
  // Off: nothing moves.
  Points off = cloud;
  CHECK(project_outliers(off, sigma, 0.0, 16, 2) == 0);
  CHECK(off == cloud);
}
