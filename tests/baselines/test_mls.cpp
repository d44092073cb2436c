#include "pcsd/baselines/mls.hpp"
#include "pcsd/core/io.hpp"
#include "pcsd/metrics/evaluate.hpp"
#include "pcsd/metrics/noise.hpp"
#include "support/files.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

using namespace pcsd;

namespace {
template <class Dist>
double mse(const Points& p, Dist dist) {
  double s = 0;
  for (const auto& x : p) s += dist(x) * dist(x);
  return s / static_cast<double>(p.size());
}
Points run_mls(const Points& noisy, double sigma, MlsDenoiser::Params params = {}, int threads = 2) {
  RunContext ctx;
  ctx.threads = threads;
  ctx.sigma = sigma;
  return MlsDenoiser(params).denoise(Cloud{noisy, {}}, ctx);
}
}  // namespace

TEST_CASE("MLS reduces the error on a noisy sphere and a noisy plane at least 3x", "[baselines][mls]") {
  const auto sphere_dist = [](const Vec3& x) { return x.norm() - 1.0; };
  const Points sphere = test::noisy(test::sphere(4000, 1.0, 1), 0.01, 2);
  const double before_s = mse(sphere, sphere_dist), after_s = mse(run_mls(sphere, 0.01), sphere_dist);
  INFO("sphere " << before_s << " -> " << after_s);
  CHECK(after_s * 3.0 < before_s);

  const auto plane_dist = [](const Vec3& x) { return x.z(); };
  const Points plane = test::noisy(test::plane(4000, 2.0, 3), 0.01, 4);
  const double before_p = mse(plane, plane_dist), after_p = mse(run_mls(plane, 0.01), plane_dist);
  INFO("plane " << before_p << " -> " << after_p);
  CHECK(after_p * 3.0 < before_p);

  SECTION("with the radius in spacing units") {
    MlsDenoiser::Params spacing;
    spacing.radius_units = "spacing";
    spacing.radius = 3.0;
    CHECK(mse(run_mls(plane, 0.0, spacing), plane_dist) * 3.0 < before_p);
  }
  SECTION("also with a k-neighbourhood and order 1") {
    MlsDenoiser::Params knn;
    knn.neighbourhood = "knn";
    knn.k = 40;
    knn.order = 1;
    CHECK(mse(run_mls(plane, 0.01, knn), plane_dist) * 3.0 < before_p);
  }
}

TEST_CASE("MLS is deterministic across thread counts and keeps degenerate clouds finite", "[baselines][mls]") {
  const Points sphere = test::noisy(test::sphere(2000, 1.0, 5), 0.02, 6);
  CHECK(run_mls(sphere, 0.02, {}, 1) == run_mls(sphere, 0.02, {}, 3));
  for (const Points& degenerate : {Points(20, Vec3(1, 1, 1)), Points{Vec3(0, 0, 0), Vec3(1, 0, 0)},
                                   [] { Points l; for (int i = 0; i < 50; ++i) l.emplace_back(0.01 * i, 0, 0); return l; }()}) {
    const Points out = run_mls(degenerate, 0.01);
    REQUIRE(out.size() == degenerate.size());
    for (const auto& p : out) CHECK(p.allFinite());
  }
}

TEST_CASE("MLS lowers the error on fandisk (sigma = 0.01) at least 3x", "[baselines][mls][data]") {
  const Mesh fandisk = io::read_mesh(test::data_file("meshes/fandisk.off"));
  const Points noisy = add_gaussian_noise(fandisk.vertices, 0.01, 1);
  const double before = evaluate(noisy, fandisk).mse, after = evaluate(run_mls(noisy, 0.01), fandisk).mse;
  INFO(before << " -> " << after);
  CHECK(after * 3.0 < before);
}

TEST_CASE("robust MLS ignores neighbours far off the surface that plain MLS follows", "[baselines][mls]") {
  // A noisy plane with every 5th point lifted by 10σ: plain least squares bends the surface towards the
  // lifted points; the biweight gives them no weight.
  Points cloud = test::noisy(test::plane(6000, 2.0, 11), 0.01, 12);
  std::vector<char> lifted(cloud.size(), 0);
  for (std::size_t i = 0; i < cloud.size(); i += 5) cloud[i].z() += 0.1, lifted[i] = 1;
  auto inlier_mse = [&](const Points& out) {
    double s = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < out.size(); ++i)
      if (!lifted[i]) s += out[i].z() * out[i].z(), ++n;
    return s / static_cast<double>(n);
  };
  const MlsDenoiser::Params robust;  // the default: robust = 3
  MlsDenoiser::Params least_squares;
  least_squares.robust = 0.0;
  REQUIRE(robust.robust > 0.0);
  const double plain = inlier_mse(run_mls(cloud, 0.01, least_squares)), reweighted = inlier_mse(run_mls(cloud, 0.01, robust));
  INFO("inliers: plain " << plain << ", robust " << reweighted);
  CHECK(reweighted < 0.6 * plain);
  SECTION("without a known σ the option does nothing") {
    CHECK(run_mls(cloud, 0.0, robust) == run_mls(cloud, 0.0, least_squares));
  }
}

TEST_CASE("robust MLS does not cut a coarse model's shape away when σ is below its misfit", "[baselines][mls][data]") {
  // cow.off's 2904 vertices with 0.1% noise: the shape departs from a quadric over the fit's window by
  // more than σ, and a cut at 3σ alone left a few neighbours per fit (3.3× the input's MSE; 11× at σ/2).
  const Mesh cow = io::read_mesh(test::data_file("meshes/cow.off"));
  const double sigma = 0.001 * BoundingBox::of(cow.vertices).largest_side();
  const Points noisy = add_gaussian_noise(cow.vertices, sigma, 1);
  MlsDenoiser::Params pilot;  // as the pcsd pilot runs it: radius by σ and spacing
  pilot.radius_units = "auto";
  const double before = evaluate(noisy, cow).mse;
  for (double given : {sigma, 0.5 * sigma}) {
    const double after = evaluate(run_mls(noisy, given, pilot), cow).mse;
    INFO("sigma given " << given << ": " << before << " -> " << after);
    CHECK(after < 2.0 * before);
  }
}
