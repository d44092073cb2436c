#include "pcsd/baselines/mls.hpp"
#include "pcsd/pipeline/run_config.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>

using namespace pcsd;

namespace {
/// A fast but complete configuration for small synthetic clouds (every stage runs, both phases).
RunConfig small_config(std::vector<std::string> sets) {
  sets.insert(sets.begin(), {"similarity.window=40", "laplacian.eigenvectors=20"});
  return RunConfig::load("", sets);
}
template <class Dist>
double mse(const Points& p, Dist dist) {
  double s = 0;
  for (const auto& x : p) s += dist(x) * dist(x);
  return s / static_cast<double>(p.size());
}
/// The MSE of `out` over the points whose clean position lies above height z.
template <class Dist>
double mse_above(const Points& out, const Points& clean, double z, Dist dist) {
  Points cap;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (clean[i].z() > z) cap.push_back(out[i]);
  return mse(cap, dist);
}
const auto count = [](const RunSummary& r, const char* key) { return std::get<long long>(*r.find(key)); };
const auto mean = [](const RunSummary& r, const char* key) { return std::get<double>(*r.find(key)); };
}  // namespace

TEST_CASE("end to end: the collaborative method cuts the error on a noisy sphere at least 3x", "[pipeline]") {
  const auto dist = [](const Vec3& x) { return x.norm() - 1.0; };
  const Points noisy = test::noisy(test::sphere(2500, 1.0, 1), 0.02, 2);
  RunSummary summary;
  const Points out = denoise(small_config({"noise.sigma=0.02"}), Cloud{noisy, {}}, 2, &summary);
  REQUIRE(out.size() == noisy.size());
  INFO(summary.to_text());
  CHECK(mse(out, dist) * 3.0 < mse(noisy, dist));
  CHECK(std::get<long long>(*summary.find("phase2.points_without_estimate")) == 0);
  CHECK(std::get<double>(*summary.find("phase1.mean_group_size")) > 4.0);
}

TEST_CASE("end to end on a noisy cube: 3x lower error, and edges sharper than MLS", "[pipeline]") {
  const double s = 1.0;
  const auto dist = [&](const Vec3& x) { return test::cube_distance(x, s); };
  const Points clean = test::cube(4000, s, 3);
  const Points noisy = test::noisy(clean, 0.01, 4);
  const Points out = denoise(small_config({"noise.sigma=0.01"}), Cloud{noisy, {}}, 2, nullptr);
  RunContext ctx;
  ctx.threads = 2;
  const Points mls = MlsDenoiser(MlsDenoiser::Params{}).denoise(Cloud{noisy, {}}, ctx);
  CHECK(mse(out, dist) * 3.0 < mse(noisy, dist));
  // Points whose clean position is within 0.05 of an edge.
  Points near_out, near_mls;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const Vec3 a = clean[i].cwiseAbs();
    int on_edge = 0;
    for (int d = 0; d < 3; ++d) on_edge += a[d] > s / 2 - 0.05 ? 1 : 0;
    if (on_edge >= 2) near_out.push_back(out[i]), near_mls.push_back(mls[i]);
  }
  REQUIRE(near_out.size() > 100);
  INFO("edges: pcsd " << mse(near_out, dist) << " mls " << mse(near_mls, dist));
  CHECK(mse(near_out, dist) < mse(near_mls, dist));
}

TEST_CASE("stray points far from the surface end on it (pipeline.outliers)", "[pipeline]") {
  const auto dist = [](const Vec3& x) { return x.norm() - 1.0; };
  Points cloud = test::noisy(test::sphere(2500, 1.0, 1), 0.02, 2);  // σ ≈ 0.28 spacings
  const std::size_t surface = cloud.size();
  Rng rng(3);
  while (cloud.size() < surface + 25) {  // 1%: uniform in the box grown by 0.3, kept 0.3 or more off the sphere
    const Vec3 x = Vec3::Constant(-1.3) + 2.6 * rng.uniform3();
    if (std::abs(dist(x)) >= 0.3) cloud.push_back(x);
  }
  // Under the sanitizers (PCSD_TEST_QUICK) phase I only: the step follows the last phase either way.
  std::vector<std::string> sets{"noise.sigma=0.02"};
  if (std::getenv("PCSD_TEST_QUICK")) sets.push_back("pipeline.phases=1");
  RunSummary on_summary, off_summary;
  const Points off = denoise(small_config(sets), Cloud{cloud, {}}, 2, &off_summary);
  sets.push_back("pipeline.outliers=6");
  const Points on = denoise(small_config(sets), Cloud{cloud, {}}, 2, &on_summary);
  INFO(on_summary.to_text());
  CHECK(count(on_summary, "outliers_projected") >= 25);
  CHECK(off_summary.find("outliers_projected") == nullptr);  // off by default
  const Points strays_on(on.begin() + static_cast<std::ptrdiff_t>(surface), on.end());
  const Points strays_off(off.begin() + static_cast<std::ptrdiff_t>(surface), off.end());
  CHECK(mse(strays_on, dist) < 0.02 * 0.02);
  CHECK(mse(strays_off, dist) > 0.05);  // where no patch moves them
  CHECK(mse(on, dist) * 10.0 < mse(off, dist));
}

TEST_CASE("a second phase-II pass starts from the first pass's output and is reported apart", "[pipeline]") {
  const auto dist = [](const Vec3& x) { return x.norm() - 1.0; };
  const Points noisy = test::noisy(test::sphere(2500, 1.0, 31), 0.02, 32);
  const Points one = denoise(small_config({"noise.sigma=0.02"}), Cloud{noisy, {}}, 2, nullptr);
  RunSummary summary;
  Points first_pass;
  const Points two = denoise(small_config({"noise.sigma=0.02", "pipeline.phase2_passes=2"}), Cloud{noisy, {}}, 2,
                             &summary, [&](const std::string& stage, const Points& p) {
                               if (stage == "phase2_pass1") first_pass = p;
                             });
  INFO(summary.to_text());
  // The first pass is the single-pass run, to the bit; the second regroups on it, so it moves points.
  CHECK(first_pass == one);
  REQUIRE(two.size() == noisy.size());
  CHECK(two != one);
  CHECK(std::get<long long>(*summary.find("phase2_pass2.groups")) > 0);
  CHECK(std::get<long long>(*summary.find("phase2_pass2.points_without_estimate")) == 0);
  INFO("MSE: noisy " << mse(noisy, dist) << ", one pass " << mse(one, dist) << ", two " << mse(two, dist));
  CHECK(mse(two, dist) * 3.0 < mse(noisy, dist));
  CHECK(mse(two, dist) < 1.1 * mse(one, dist));
}

TEST_CASE("the output does not depend on the thread count", "[pipeline]") {
  const Points noisy = test::noisy(test::sphere(1500, 1.0, 5), 0.02, 6);
  const RunConfig c = small_config({"noise.sigma=auto"});
  CHECK(denoise(c, Cloud{noisy, {}}, 1, nullptr) == denoise(c, Cloud{noisy, {}}, 3, nullptr));
}

TEST_CASE("degenerate clouds come back finite", "[pipeline]") {
  for (const Points& p : {Points(40, Vec3(1, 2, 3)), test::plane(200, 1.0, 7),
                          [] { Points l; for (int i = 0; i < 60; ++i) l.emplace_back(0.01 * i, 0.0, 0.0); return l; }()}) {
    const Points out = denoise(small_config({}), Cloud{p, {}}, 2, nullptr);
    REQUIRE(out.size() == p.size());
    for (const auto& x : out) REQUIRE(x.allFinite());
  }
}

TEST_CASE("boundary seeds are found on an open square and hardly ever on a closed sphere", "[pipeline]") {
  RunSummary open, closed;
  denoise(small_config({"noise.sigma=0.01", "pipeline.phases=1"}), Cloud{test::noisy(test::plane(2000, 1.0, 21), 0.01, 22), {}}, 2, &open);
  denoise(small_config({"noise.sigma=0.02", "pipeline.phases=1"}), Cloud{test::noisy(test::sphere(2000, 1.0, 23), 0.02, 24), {}}, 2, &closed);
  // On the square, the seeds within about r0/3 of the rim: a few per cent of them.
  CHECK(count(open, "phase1.boundary_groups") > 0.05 * count(open, "phase1.groups"));
  CHECK(count(closed, "phase1.boundary_groups") < 0.02 * count(closed, "phase1.groups"));
}

TEST_CASE("patches in a sparse region are grown, not skipped, and its points come out better", "[pipeline]") {
  // A sphere with a cap at a quarter of the density: a ball of r0 (× the median spacing) around a cap
  // point holds about a quarter of the points it holds elsewhere.
  const auto dist = [](const Vec3& x) { return x.norm() - 1.0; };
  Points clean;
  std::size_t k = 0;
  // Fewer points under the sanitizers (PCSD_TEST_QUICK), where the two runs took 270 s at 4000.
  for (const Vec3& p : test::sphere(std::getenv("PCSD_TEST_QUICK") ? 2000 : 4000, 1.0, 7))
    if (p.z() < 0.5 || k++ % 4 == 0) clean.push_back(p);
  const Points noisy = test::noisy(clean, 0.01, 8);
  auto cap_mse = [&](const Points& out) { return mse_above(out, clean, 0.55, dist); };
  RunSummary grown, skipped;
  const Points g = denoise(small_config({"noise.sigma=0.01", "patch.sparse=grow"}), Cloud{noisy, {}}, 2, &grown);
  const Points s = denoise(small_config({"noise.sigma=0.01", "patch.sparse=skip"}), Cloud{noisy, {}}, 2, &skipped);
  INFO("cap MSE: noisy " << cap_mse(noisy) << ", grown " << cap_mse(g) << ", skipped " << cap_mse(s));
  CHECK(count(grown, "phase1.skipped_groups") == 0);
  CHECK(count(grown, "phase2.points_without_estimate") == 0);
  CHECK(count(skipped, "phase1.skipped_groups") > 0);
  CHECK(cap_mse(g) < cap_mse(s));
  CHECK(cap_mse(g) * 2.0 < cap_mse(noisy));
}

TEST_CASE("patch.max_points caps the patches of a dense region, and its points still come out better", "[pipeline]") {
  // A sphere with a cap at about nine times the density: a ball of r0 (× the median spacing) around a cap
  // point holds about nine times the points it holds elsewhere, and a group of 16 such patches about 2500.
  const auto dist = [](const Vec3& x) { return x.norm() - 1.0; };
  const bool quick = std::getenv("PCSD_TEST_QUICK") != nullptr;  // the uncapped run's large groups under ASan
  Points clean = test::sphere(quick ? 1000 : 2000, 1.0, 11);
  for (const Vec3& p : test::sphere(quick ? 8000 : 16000, 1.0, 12))
    if (p.z() > 0.9) clean.push_back(p);
  const Points noisy = test::noisy(clean, 0.01, 13);
  auto cap_mse = [&](const Points& out) { return mse_above(out, clean, 0.92, dist); };
  RunSummary whole, capped;
  const Points w = denoise(small_config({"noise.sigma=0.01"}), Cloud{noisy, {}}, 2, &whole);
  const Points c = denoise(small_config({"noise.sigma=0.01", "patch.max_points=32"}), Cloud{noisy, {}}, 2, &capped);
  INFO("largest group: whole " << count(whole, "phase1.largest_group_points") << ", capped "
                               << count(capped, "phase1.largest_group_points"));
  INFO("cap MSE: noisy " << cap_mse(noisy) << ", whole " << cap_mse(w) << ", capped " << cap_mse(c));
  CHECK(count(whole, "phase1.largest_group_points") > 16 * 32);
  for (const char* key : {"phase1.largest_group_points", "phase2.largest_group_points"})
    CHECK(count(capped, key) <= 16 * 32);
  CHECK(count(capped, "phase2.points_without_estimate") == 0);
  CHECK(cap_mse(c) * 2.0 < cap_mse(noisy));
  CHECK(mse(c, dist) * 3.0 < mse(noisy, dist));
}

TEST_CASE("patch.shared: once enters a point that several members hold once per group", "[pipeline]") {
  const auto dist = [](const Vec3& x) { return x.norm() - 1.0; };
  const Points noisy = test::noisy(test::sphere(2500, 1.0, 41), 0.02, 42);
  RunSummary all, once;
  denoise(small_config({"noise.sigma=0.02"}), Cloud{noisy, {}}, 2, &all);
  const Points out = denoise(small_config({"noise.sigma=0.02", "patch.shared=once"}), Cloud{noisy, {}}, 2, &once);
  INFO("group points: all " << mean(all, "phase1.mean_group_points") << ", once " << mean(once, "phase1.mean_group_points"));
  // Phase I matches on the same pilot, so the groups are the same; only their overlap is left out.
  CHECK(mean(once, "phase1.mean_group_size") == mean(all, "phase1.mean_group_size"));
  CHECK(mean(once, "phase1.mean_group_points") < 0.6 * mean(all, "phase1.mean_group_points"));
  // No point of the seed's own patch is left out, so every point still has an estimate.
  CHECK(count(once, "phase2.points_without_estimate") == 0);
  CHECK(mse(out, dist) * 3.0 < mse(noisy, dist));
}

TEST_CASE("a cloud denser than σ runs on a random subset at spacing σ, and the other points are projected onto it",
          "[pipeline]") {
  // 10⁴ points on the unit sphere, ≈ 0.05 apart with the noise; at σ = 0.1, r0 (2.5 spacings) would be 1.2σ.
  const auto dist = [](const Vec3& x) { return x.norm() - 1.0; };
  const Points noisy = test::noisy(test::sphere(10000, 1.0, 11), 0.1, 12);
  RunSummary thinned, floored;
  const Points out = denoise(small_config({"noise.sigma=0.1", "pipeline.thin_min_points=1000"}), Cloud{noisy, {}}, 2, &thinned);
  REQUIRE(out.size() == noisy.size());
  for (const Vec3& x : out) REQUIRE(x.allFinite());
  INFO(thinned.to_text());
  const auto subset = std::get<long long>(*thinned.find("thin.points"));
  CHECK(subset > 2000);
  CHECK(subset < 4000);
  const double spacing = std::get<double>(*thinned.find("thin.spacing"));
  CHECK(spacing > 0.07);
  CHECK(spacing < 0.125);
  CHECK(mse(out, dist) * 4.0 < mse(noisy, dist));
  // Every point, not only the subset's, comes out near the surface.
  std::size_t far = 0;
  for (const Vec3& x : out) far += std::abs(dist(x)) > 0.2;
  CHECK(far < noisy.size() / 200);
  if (std::getenv("PCSD_TEST_QUICK")) return;  // the larger runs cost minutes under the sanitizers
  // The floor: a subset of at least thin_min_points (the default, 3·10⁴, leaves this cloud whole).
  denoise(small_config({"noise.sigma=0.1", "pipeline.thin_min_points=5000"}), Cloud{noisy, {}}, 2, &floored);
  const auto floor_subset = std::get<long long>(*floored.find("thin.points"));
  CHECK(floor_subset > 4700);
  CHECK(floor_subset < 5300);
  const Points full = denoise(small_config({"noise.sigma=0.1"}), Cloud{noisy, {}}, 2, nullptr);
  INFO("MSE: noisy " << mse(noisy, dist) << ", subset " << mse(out, dist) << ", every point " << mse(full, dist));
  CHECK(mse(out, dist) < mse(full, dist));
}
