#include "pcsd/baselines/mls.hpp"
#include "pcsd/core/error.hpp"
#include "pcsd/core/io.hpp"
#include "pcsd/core/local_fit.hpp"
#include "pcsd/core/random.hpp"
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

TEST_CASE("fitted_height_variance is the variance of a fit's height under noise", "[baselines][mls]") {
  // Fixed tangential positions in a unit disk, heights z = 0.3 u² − 0.2 uv + noise: the spread of the fitted
  // height above x over many noise draws against the formula (the frame barely moves at this noise).
  Rng rng(21);
  std::vector<Vec3> base;
  while (base.size() < 80) {
    const double u = 2.0 * rng.uniform() - 1.0, v = 2.0 * rng.uniform() - 1.0;
    if (u * u + v * v <= 1.0) base.emplace_back(u, v, 0.3 * u * u - 0.2 * u * v);
  }
  std::vector<Index> idx(base.size());
  std::vector<double> w(base.size());
  for (std::size_t j = 0; j < base.size(); ++j) idx[j] = static_cast<Index>(j), w[j] = std::exp(-base[j].head<2>().squaredNorm());
  const Vec3 x(0.3, -0.2, 0.0);
  const double sigma = 1e-3;
  for (int order : {1, 2}) {
    double sum = 0, sum2 = 0, formula = 0;
    const int draws = 3000;
    for (int d = 0; d < draws; ++d) {
      Points p = base;
      for (auto& q : p) q.z() += sigma * rng.normal();
      LocalQuadric fit;
      REQUIRE(fit_local_quadric(p, idx, w, 1.0, order, fit));
      const double z = fit.project(x).z();
      sum += z, sum2 += z * z;
      if (d == 0) formula = fitted_height_variance(p, idx, w, fit, x);
    }
    const double var = (sum2 - sum * sum / draws) / (draws - 1) / (sigma * sigma);
    INFO("order " << order << ": empirical " << var << ", formula " << formula);
    CHECK(formula == Approx(var).epsilon(0.1));
  }
  SECTION("uniform weights, at the centroid: the variance of a mean") {
    LocalQuadric fit;
    REQUIRE(fit_local_quadric(base, idx, {}, 1.0, 1, fit));
    CHECK(fitted_height_variance(base, idx, {}, fit, fit.frame.centroid) == Approx(1.0 / static_cast<double>(base.size())));
  }
}

TEST_CASE("MLS over a ladder of radii (LPA-ICI) widens on flat ground and not across creases", "[baselines][mls]") {
  MlsDenoiser::Params fixed, ladder;
  ladder.scales = 3;
  // A plane: the ladder climbs to its widest radius, 1.56x the base, so the height averages ~2.4x the points.
  const auto plane_dist = [](const Vec3& x) { return x.z(); };
  const Points plane = test::noisy(test::plane(4000, 2.0, 31), 0.01, 32);
  const double plane_fixed = mse(run_mls(plane, 0.01, fixed), plane_dist), plane_ladder = mse(run_mls(plane, 0.01, ladder), plane_dist);
  INFO("plane: fixed " << plane_fixed << ", ladder " << plane_ladder);
  CHECK(plane_ladder < 0.7 * plane_fixed);
  // A cube: near its edges and corners a wider fit's bias stops the ladder, so it does not round them more.
  const double side = 2.0;
  const auto cube_dist = [&](const Vec3& x) { return test::cube_distance(x, side); };
  const Points cube = test::noisy(test::cube(6000, side, 33), 0.02, 34);  // spacing ≈ 0.06: σ above ladder_min_noise
  const double cube_fixed = mse(run_mls(cube, 0.02, fixed), cube_dist), cube_ladder = mse(run_mls(cube, 0.02, ladder), cube_dist);
  INFO("cube: fixed " << cube_fixed << ", ladder " << cube_ladder);
  CHECK(cube_ladder < cube_fixed);

  SECTION("deterministic across thread counts") { CHECK(run_mls(cube, 0.02, ladder, 1) == run_mls(cube, 0.02, ladder, 3)); }
  SECTION("without a known σ there are no intervals to compare: the base radius alone") {
    MlsDenoiser::Params spacing = fixed, spacing_ladder = ladder;
    spacing.radius_units = spacing_ladder.radius_units = "spacing";
    spacing.radius = spacing_ladder.radius = 3.0;
    CHECK(run_mls(plane, 0.0, spacing_ladder) == run_mls(plane, 0.0, spacing));
  }
  SECTION("nearly clean (σ below ladder_min_noise spacings): the base radius alone") {
    const Points clean = test::noisy(test::plane(4000, 2.0, 31), 0.001, 35);  // spacing ≈ 0.03
    CHECK(run_mls(clean, 0.001, ladder) == run_mls(clean, 0.001, fixed));
    MlsDenoiser::Params always = ladder;
    always.ladder_min_noise = 0.0;
    CHECK_FALSE(run_mls(clean, 0.001, always) == run_mls(clean, 0.001, fixed));
  }
  SECTION("a k-neighbourhood has no ladder: a config error") {
    MlsDenoiser::Params knn = ladder;
    knn.neighbourhood = "knn";
    CHECK_THROWS_AS(run_mls(plane, 0.01, knn), ConfigError);
  }
}
