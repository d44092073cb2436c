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
