#include "pcsd/core/random.hpp"
#include "pcsd/metrics/evaluate.hpp"
#include "pcsd/metrics/mesh_distance.hpp"
#include "pcsd/metrics/noise.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

using namespace pcsd;

namespace {
/// A mesh of random triangles, some of them degenerate.
Mesh random_mesh(std::size_t triangles, std::uint64_t seed) {
  Rng rng(seed);
  Mesh m;
  for (std::size_t t = 0; t < triangles; ++t) {
    const Vec3 a = rng.uniform3();
    Vec3 b = a + 0.2 * (rng.uniform3() - Vec3::Constant(0.5));
    Vec3 c = a + 0.2 * (rng.uniform3() - Vec3::Constant(0.5));
    if (t % 17 == 0) c = a + 0.5 * (b - a);  // collinear
    if (t % 23 == 0) b = a;                  // repeated corner
    const Index base = static_cast<Index>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), {a, b, c});
    m.triangles.push_back({base, base + 1, base + 2});
  }
  return m;
}
}  // namespace

TEST_CASE("closest point on a triangle is never beaten by dense samples of it", "[metrics]") {
  Rng rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a = rng.normal3(), b = rng.normal3(), c = rng.normal3();
    const Vec3 p = 2.0 * rng.normal3();
    const Vec3 q = closest_point_on_triangle(p, a, b, c);
    // q lies on the triangle: barycentric coordinates in [0, 1].
    const Vec3 n = (b - a).cross(c - a);
    CHECK(std::abs((q - a).dot(n.normalized())) < 1e-9);
    const double best = (q - p).squaredNorm();
    for (int i = 0; i <= 60; ++i)
      for (int j = 0; i + j <= 60; ++j) {
        const Vec3 s = a + (i / 60.0) * (b - a) + (j / 60.0) * (c - a);
        REQUIRE((s - p).squaredNorm() >= best - 1e-12);
      }
  }
}

TEST_CASE("BVH point-to-mesh distance equals brute force", "[metrics]") {
  const Mesh mesh = random_mesh(600, 9);
  const MeshDistance bvh(mesh);
  Rng rng(10);
  for (int q = 0; q < 500; ++q) {
    const Vec3 p = 1.4 * rng.uniform3() - Vec3::Constant(0.2);
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& t : mesh.triangles)
      brute = std::min(brute, (closest_point_on_triangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]) - p).squaredNorm());
    const auto hit = bvh.closest(p);
    REQUIRE(hit.dist2 == Approx(brute).margin(1e-15));
    CHECK((hit.point - p).squaredNorm() == Approx(hit.dist2).margin(1e-15));
  }
}

TEST_CASE("MSE, MedSq and friends on a sphere with known offsets", "[metrics]") {
  const Mesh sphere = test::uv_sphere(64, 128, 1.0);
  Points pts = test::sphere(2000, 1.0, 4);
  // Push every point 0.01 outwards: the distance to the (slightly inscribed) mesh is ≈ 0.01.
  for (auto& p : pts) p *= 1.01;
  const ErrorReport r = evaluate(pts, sphere);
  CHECK(r.points == 2000);
  CHECK(std::sqrt(r.mse) == Approx(0.01).epsilon(0.05));
  CHECK(std::sqrt(r.medsq) == Approx(0.01).epsilon(0.05));
  CHECK(r.mean_distance == Approx(0.01).epsilon(0.05));
  CHECK(r.hausdorff >= r.mean_distance);
  CHECK(r.chamfer > 0.0);
}

TEST_CASE("alignment (eq. 11) removes a rigid motion and never increases the error", "[metrics]") {
  const Mesh cube_mesh = [] {
    Mesh c;
    c.vertices = {{-0.5, -0.5, -0.5}, {0.5, -0.5, -0.5}, {0.5, 0.5, -0.5}, {-0.5, 0.5, -0.5},
                  {-0.5, -0.5, 0.5},  {0.5, -0.5, 0.5},  {0.5, 0.5, 0.5},  {-0.5, 0.5, 0.5}};
    c.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                   {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
    return c;
  }();
  const Points clean = test::cube(3000, 1.0, 8);
  const Eigen::AngleAxisd rot(0.05, Vec3(1, 2, 3).normalized());
  Points moved;
  for (const auto& p : clean) moved.push_back(rot * p + Vec3(0.02, -0.01, 0.015));
  const ErrorReport plain = evaluate(moved, cube_mesh);
  EvalOptions opt;
  opt.align = true;
  const ErrorReport aligned = evaluate(moved, cube_mesh, opt);
  CHECK(aligned.aligned);
  CHECK(aligned.mse <= plain.mse);
  CHECK(aligned.mse < 1e-3 * plain.mse);
}

TEST_CASE("Gaussian noise has the requested statistics and is reproducible", "[metrics][noise]") {
  const Points zero(100000, Vec3::Zero());
  const double sigma = 0.02;
  const Points n = add_gaussian_noise(zero, sigma, 1);
  Vec3 mean = Vec3::Zero(), var = Vec3::Zero();
  for (const auto& p : n) mean += p;
  mean /= static_cast<double>(n.size());
  for (const auto& p : n) var += (p - mean).cwiseAbs2();
  var /= static_cast<double>(n.size() - 1);
  for (int d = 0; d < 3; ++d) {
    CHECK(std::abs(mean[d]) < 4 * sigma / std::sqrt(static_cast<double>(n.size())));
    CHECK(std::sqrt(var[d]) == Approx(sigma).epsilon(0.01));
  }
  double cross = 0;  // coordinates are independent
  for (const auto& p : n) cross += p.x() * p.y();
  CHECK(std::abs(cross / static_cast<double>(n.size())) < 4 * sigma * sigma / std::sqrt(static_cast<double>(n.size())));
  CHECK(add_gaussian_noise(zero, sigma, 1) == n);
  CHECK(add_gaussian_noise(zero, sigma, 2) != n);
}

TEST_CASE("surface sampling is area-uniform", "[metrics]") {
  Mesh m;  // two triangles: areas 1/2 and 3/2
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {10, 0, 0}, {13, 0, 0}, {10, 1, 0}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  const Points s = sample_surface(m, 40000, 3);
  std::size_t in_second = 0;
  for (const auto& p : s) in_second += p.x() >= 10.0 ? 1 : 0;
  CHECK(static_cast<double>(in_second) / s.size() == Approx(0.75).margin(0.01));
}

TEST_CASE("sampled points and the noise added to them are independent for the same seed", "[metrics]") {
  // `pcsd sample --seed s` then `pcsd noise --seed s` (the benchmark scripts' inputs): with one shared
  // stream each point's noise was a function of the numbers that placed it, correlated with its
  // position by up to −0.19 here.
  Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const std::size_t n = 20000;
  for (const std::uint64_t seed : {1, 2, 3}) {
    const Points clean = sample_surface(m, n, seed);
    const Points noisy = add_gaussian_noise(clean, 1.0, seed);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 2; ++b) {
        double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const double x = noisy[i](a) - clean[i](a), y = clean[i](b);
          sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
        }
        const double N = static_cast<double>(n);
        const double r = (sxy / N - sx / N * sy / N) / std::sqrt((sxx / N - sx * sx / (N * N)) * (syy / N - sy * sy / (N * N)));
        INFO("seed " << seed << ": noise coordinate " << a << " against position coordinate " << b);
        CHECK(std::abs(r) < 5.0 / std::sqrt(N));  // 5 standard errors of a zero correlation
      }
  }
}
