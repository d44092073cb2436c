#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/random.hpp"
#include "pcsd/similarity/quadratic_distance.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

using namespace pcsd;

namespace {
/// A curved, asymmetric patch z = f(x, y) over the unit disc, so the alignment is unique.
Points curved_patch(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  Points p;
  while (p.size() < n) {
    const double x = 2 * rng.uniform() - 1, y = 2 * rng.uniform() - 1;
    if (x * x + y * y > 1) continue;
    p.emplace_back(x, y, 0.3 * x * x - 0.2 * y * y + 0.15 * x * y + 0.1 * x * x * x);
  }
  return p;
}

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

double angle_between(const Mat3& a, const Mat3& b) { return Eigen::AngleAxisd(a.transpose() * b).angle(); }

struct Case {
  double angle_deg;
  Vec3 axis, shift;
};
}  // namespace

TEST_CASE("quadratic-distance ICP recovers rotations up to 30° and translations of a curved patch", "[similarity]") {
  const Points ref = curved_patch(300, 1);
  Rng rng(5);
  for (const char* init : {"mean", "pca"})
    for (const bool resampled : {false, true})
      for (const Case& c : {Case{0, Vec3::UnitZ(), Vec3(5.2, -0.1, 0.05)}, Case{12, Vec3(1, 2, 3), Vec3(-4.7, 0.1, 0.2)},
                            Case{30, Vec3(0, 0, 1), Vec3(0.5, 5.4, -0.3)}, Case{25, Vec3(1, -1, 0.5), Vec3(0, 0, 5.4)},
                            Case{30, Vec3(-2, 1, 1), Vec3(4.1, 3.1, 0.1)}}) {
        const Eigen::AngleAxisd rot(c.angle_deg * 3.14159265358979 / 180, c.axis.normalized());
        // The candidate is the reference moved away by (rot, shift); ICP must find the inverse. The copy is
        // placed far away so that per-point surface fits (over the whole cloud) see one surface each.
        Points cloud = ref;
        const Points source = resampled ? curved_patch(300, 99) : ref;
        for (const Vec3& x : source) cloud.push_back(rot * x + c.shift + (resampled ? Vec3(0.002 * Vec3(rng.normal(), rng.normal(), rng.normal())) : Vec3::Zero()));
        std::vector<Index> ri, ci;
        for (Index i = 0; i < 300; ++i) ri.push_back(i), ci.push_back(300 + i);
        QuadraticDistanceMatcher::Params params;
        params.init = init;
        params.max_iterations = 100;
        const QuadraticDistanceMatcher matcher(params);
        const KdTree tree(cloud);
        const auto model = matcher.prepare_cloud(cloud, tree, 0.0, 1);
        const auto reference = matcher.prepare(*model, ri);
        const Alignment a = matcher.align(*model, *reference, ci, kNoLimit);
        INFO(init << " resampled=" << resampled << " angle=" << c.angle_deg);
        CHECK(a.converged);
        const Mat3 want = rot.toRotationMatrix().transpose();
        CHECK(angle_between(a.transform.R, want) < (resampled ? 0.02 : 1e-6));
        // Where the moved patch lands, relative to where it belongs (the patch is 2 units wide). A resampled,
        // noisy copy can still slide ~1-2% of its width along this gently curved surface at no cost in
        // surface distance, which is what the collaborative patch needs (checked below).
        double rms = 0.0;
        for (const Vec3& x : ref) rms += (a.transform(rot * x + c.shift) - x).squaredNorm();
        rms = std::sqrt(rms / static_cast<double>(ref.size()));
        CHECK(rms < (resampled ? 0.05 : 1e-6));
        CHECK(a.distance < (resampled ? 0.004 : 1e-6));  // noise 0.002 on the resampled copy
      }
}

TEST_CASE("the patch distance separates different shapes", "[similarity]") {
  const Points ref = curved_patch(300, 1);
  Points cloud = ref;
  Rng rng(2);
  for (int i = 0; i < 300; ++i) {  // a flat disc, away from the first patch: a different shape
    double x, y;
    do x = 2 * rng.uniform() - 1, y = 2 * rng.uniform() - 1;
    while (x * x + y * y > 1);
    cloud.emplace_back(x + 5.0, y, 0.0);
  }
  std::vector<Index> ri, ci;
  for (Index i = 0; i < 300; ++i) ri.push_back(i), ci.push_back(300 + i);
  const QuadraticDistanceMatcher matcher(QuadraticDistanceMatcher::Params{});
  const KdTree tree(cloud);
  const auto model = matcher.prepare_cloud(cloud, tree, 0.0, 1);
  const auto reference = matcher.prepare(*model, ri);
  CHECK(matcher.align(*model, *reference, ci, kNoLimit).distance > 0.02);
  CHECK(matcher.align(*model, *reference, ri, kNoLimit).distance < 1e-6);
}
