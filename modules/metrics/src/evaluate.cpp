#include "pcsd/metrics/evaluate.hpp"

#include "pcsd/core/error.hpp"
#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/parallel.hpp"
#include "pcsd/core/random.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pcsd {

std::vector<double> squared_distances(const Points& points, const MeshDistance& surface, int threads) {
  std::vector<double> d2(points.size());
  parallel_for(points.size(), threads, [&](std::size_t i) { d2[i] = surface.closest(points[i]).dist2; }, 256);
  return d2;
}

std::string distance_table(const Points& points, const std::vector<double>& squared) {
  PCSD_CHECK(points.size() == squared.size(), "one squared distance per point");
  std::string text;
  for (std::size_t i = 0; i < points.size(); ++i)
    text += fmt::format("{} {} {} {}\n", points[i].x(), points[i].y(), points[i].z(), std::sqrt(squared[i]));
  return text;
}

namespace {
double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
Points transformed(const Points& points, const RigidTransform& T) {
  Points out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = T(points[i]);
  return out;
}
}  // namespace

RigidTransform align_to_surface(const Points& points, const MeshDistance& surface, int threads) {
  RigidTransform T;
  if (points.size() < 3) return T;
  double previous = std::numeric_limits<double>::infinity();
  Points moved = points;
  Eigen::Matrix3Xd src(3, static_cast<Eigen::Index>(points.size())), dst(3, src.cols());
  for (int iter = 0; iter < 100; ++iter) {
    std::vector<Vec3> target(points.size());
    std::vector<double> d2(points.size());
    parallel_for(points.size(), threads, [&](std::size_t i) {
      const auto c = surface.closest(moved[i]);
      target[i] = c.point;
      d2[i] = c.dist2;
    }, 256);
    const double err = mean(d2);
    // Each step cannot increase the error (closest points, then the optimal rigid fit to them).
    if (!(err < previous * (1.0 - 1e-9))) break;
    previous = err;
    for (std::size_t i = 0; i < points.size(); ++i) {
      src.col(static_cast<Eigen::Index>(i)) = points[i];
      dst.col(static_cast<Eigen::Index>(i)) = target[i];
    }
    const Eigen::Matrix4d M = Eigen::umeyama(src, dst, /*with_scaling=*/false);
    T.R = M.topLeftCorner<3, 3>();
    T.t = M.topRightCorner<3, 1>();
    moved = transformed(points, T);
  }
  return T;
}

Points sample_surface(const Mesh& mesh, std::size_t n, std::uint64_t seed) {
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    total += 0.5 * (mesh.vertices[tri[1]] - mesh.vertices[tri[0]]).cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]).norm();
    cumulative[t] = total;
  }
  Points out;
  if (!(total > 0.0)) return out;
  out.reserve(n);
  // A stream of its own: add_gaussian_noise draws stream 0, three uniforms per point as this loop does,
  // so with the same seed each point's noise was a function of the numbers that placed it (the noise's
  // correlation with the position reached −0.19 on a square, and σ̂ on a sampled box read 0.51–0.75σ).
  Rng rng(seed, 0x5A3D);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = rng.uniform() * total;
    const std::size_t t = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin()),
        cumulative.size() - 1);
    double r1 = rng.uniform(), r2 = rng.uniform();
    if (r1 + r2 > 1.0) r1 = 1.0 - r1, r2 = 1.0 - r2;
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.vertices[tri[0]];
    out.push_back(a + r1 * (mesh.vertices[tri[1]] - a) + r2 * (mesh.vertices[tri[2]] - a));
  }
  return out;
}

ErrorReport evaluate(const Points& input, const Mesh& reference, const EvalOptions& options) {
  const MeshDistance surface(reference);
  ErrorReport r;
  r.points = input.size();
  if (input.empty()) return r;
  r.aligned = options.align;
  if (options.align) r.alignment = align_to_surface(input, surface, options.threads);
  const Points points = options.align ? transformed(input, r.alignment) : input;

  std::vector<double> d2 = squared_distances(points, surface, options.threads);
  r.mse = mean(d2);
  r.medsq = median(d2);
  std::vector<double> d(d2.size());
  std::transform(d2.begin(), d2.end(), d.begin(), [](double x) { return std::sqrt(x); });
  r.mean_distance = mean(d);
  const double max_to_surface = *std::max_element(d.begin(), d.end());

  const std::size_t n_samples = options.surface_samples ? options.surface_samples : std::max<std::size_t>(10000, points.size());
  const Points samples = sample_surface(reference, n_samples, /*seed=*/0);
  const KdTree tree(points);
  std::vector<double> back(samples.size());
  parallel_for(samples.size(), options.threads, [&](std::size_t i) {
    std::vector<Neighbor> nn;
    tree.knn(samples[i], 1, nn);
    back[i] = std::sqrt(nn.front().dist2);
  }, 256);
  const double max_to_points = back.empty() ? 0.0 : *std::max_element(back.begin(), back.end());
  r.chamfer = 0.5 * (r.mean_distance + mean(back));
  r.hausdorff = std::max(max_to_surface, max_to_points);
  if (options.keep_distances) r.squared = std::move(d2);
  return r;
}

}  // namespace pcsd
