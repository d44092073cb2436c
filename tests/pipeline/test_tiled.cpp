#include "pcsd/core/error.hpp"
#include "pcsd/core/random.hpp"
#include "pcsd/pipeline/run_config.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>

using namespace pcsd;

namespace {
/// A long tube (radius 0.6, length 40, along x): much longer than a tile's halo, so tiles see only part of it.
Points tube(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  Points p(n);
  for (Vec3& x : p) {
    const double t = 40.0 * rng.uniform(), a = 2 * 3.14159265358979323846 * rng.uniform();
    x = Vec3(t, 0.6 * std::cos(a), 0.6 * std::sin(a));
  }
  return p;
}
/// Small groups and windows keep the reach (and so the halo) short; blocks make the seeding tile-invariant.
RunConfig tiled_config(std::vector<std::string> sets) {
  sets.insert(sets.begin(), {"similarity.window=24", "similarity.preselect=8", "similarity.max_group=4",
                             "laplacian.eigenvectors=12", "sampling.block=2", "similarity.descriptor_scale=window"});
  if (std::getenv("PCSD_TEST_QUICK")) sets.push_back("pipeline.phases=1");  // minutes under the sanitizers
  return RunConfig::load("", sets);
}
TileSettings tile_settings(double size, double halo = 0.0, int ranks = 1, std::string spill = "") {
  TileSettings t;
  t.size = size, t.halo = halo, t.ranks = ranks, t.spill = std::move(spill);
  return t;
}
std::size_t differing(const Points& a, const Points& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}
}  // namespace

TEST_CASE("a tiled run gives exactly the untiled output, and a halo below the reach does not", "[pipeline][tiled]") {
  const bool quick = std::getenv("PCSD_TEST_QUICK") != nullptr;  // the sanitizer run: a smaller cloud
  const Cloud noisy{test::noisy(tube(quick ? 3000 : 8000, 21), 0.04, 22), {}};
  const RunConfig config = tiled_config({"noise.sigma=0.04"});
  const Points whole = denoise(config, noisy, 2, nullptr);
  RunSummary summary;
  // Streamed: the cloud waits in a temporary file while the tiles run.
  const Points tiled = denoise(config, noisy, 2, &summary, {}, {}, tile_settings(6.0, 0.0, 1, std::filesystem::temp_directory_path()));
  INFO(summary.to_text());
  CHECK(summary.find("time.tiles.spill"));
  const double halo = std::get<double>(*summary.find("tile.halo"));
  const auto tiles = std::get<long long>(*summary.find("tiles"));
  const auto processed = std::get<long long>(*summary.find("tile.points_processed"));
  REQUIRE(tiles >= 6);
  CHECK(halo < 12.0);  // a tile and its halo leave out part of the tube
  CHECK(processed < tiles * static_cast<long long>(noisy.size()) * 3 / 4);
  REQUIRE(tiled.size() == whole.size());
  CHECK(differing(tiled, whole) == 0);
  if (quick) return;
  // The check can fail: a halo far below the reach changes points near the tiles' sides.
  const Points narrow = denoise(config, noisy, 2, nullptr, {}, {}, tile_settings(6.0, 0.3));
  CHECK(differing(narrow, whole) > 0);
}

TEST_CASE("a second phase-II pass is tile-invariant: the halo grows by its reach", "[pipeline][tiled]") {
  if (std::getenv("PCSD_TEST_QUICK")) return;  // the sanitizer run has the test above
  const Cloud noisy{test::noisy(tube(8000, 25), 0.04, 26), {}};
  const RunConfig config = tiled_config({"noise.sigma=0.04", "pipeline.phase2_passes=2"});
  const Points whole = denoise(config, noisy, 2, nullptr);
  RunSummary one_pass, two_passes;
  denoise(tiled_config({"noise.sigma=0.04"}), noisy, 2, &one_pass, {}, {}, tile_settings(6.0));
  const Points tiled = denoise(config, noisy, 2, &two_passes, {}, {}, tile_settings(6.0));
  CHECK(std::get<double>(*two_passes.find("tile.halo")) > std::get<double>(*one_pass.find("tile.halo")));
  REQUIRE(tiled.size() == whole.size());
  CHECK(differing(tiled, whole) == 0);
}

TEST_CASE("a dense cloud's subset and projection are tile-invariant too", "[pipeline][tiled]") {
  // σ ≈ 1.5 spacings: the run takes a random subset at spacing σ and projects the other points onto it.
  if (std::getenv("PCSD_TEST_QUICK")) return;  // the sanitizer run has the test above
  const Cloud noisy{test::noisy(tube(8000, 23), 0.2, 24), {}};
  // One phase: the subset and the projection are what this case adds to the one above.
  const RunConfig config = tiled_config({"noise.sigma=0.2", "pipeline.thin_min_points=500", "pipeline.phases=1"});
  RunSummary one, summary;
  const Points whole = denoise(config, noisy, 2, &one);
  REQUIRE(one.find("thin.points"));
  const Points tiled = denoise(config, noisy, 2, &summary, {}, {}, tile_settings(8.0));
  INFO(summary.to_text());
  const auto tiles = std::get<long long>(*summary.find("tiles"));
  CHECK(tiles >= 4);
  CHECK(std::get<long long>(*summary.find("tile.points_processed")) < tiles * static_cast<long long>(noisy.size()) * 3 / 4);
  CHECK(differing(tiled, whole) == 0);
}

TEST_CASE("each process's share of the tiles, run on only the points it reads, gives the untiled output", "[pipeline][tiled]") {
  // What an MPI run does (apps/mpi.cpp), without MPI: plan on the whole cloud, then every share alone.
  const Cloud noisy{test::noisy(tube(std::getenv("PCSD_TEST_QUICK") ? 2000 : 3000, 27), 0.04, 28), {}};
  const RunConfig config = tiled_config({"noise.sigma=0.04", "pipeline.phases=1"});
  const Points whole = denoise(config, noisy, 2, nullptr);
  const PreparedRun run = prepare_run(config, noisy, 2, nullptr);
  constexpr int kRanks = 3;
  const TilePlan plan = plan_tiles(*run.denoiser, run.centred, run.context, tile_settings(6.0, 0.0, kRanks));
  Points out(noisy.size(), Vec3::Constant(std::nan("")));
  std::size_t held = 0;
  for (int r = 0; r < kRanks; ++r) {
    std::vector<Index> index;
    const TileWork work = plan.work(r, &index);
    REQUIRE(!work.owned.empty());
    Cloud part;
    for (const Index i : index) part.points.push_back(run.centred.points[i]);
    held += part.size();
    RunContext ctx;  // what a rank that did not plan knows: its threads and the seed
    ctx.threads = 2, ctx.seed = config.seed;
    Points mine(part.size(), Vec3::Constant(std::nan("")));
    run_tiles(*run.denoiser, work, part, ctx, mine);
    for (const auto& own : work.owned)
      for (const Index i : own) out[index[i]] = mine[i];
  }
  CHECK(held < kRanks * noisy.size());  // no share is the whole cloud
  CHECK(differing(finish_run(run, out), whole) == 0);
}

TEST_CASE("methods and configs that cannot run tiled say why", "[pipeline][tiled]") {
  const Cloud noisy{test::noisy(tube(600, 25), 0.04, 26), {}};
  auto message = [&](std::vector<std::string> sets) {
    try {
      denoise(RunConfig::load("", sets), noisy, 1, nullptr, {}, {}, tile_settings(6.0));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message({"noise.sigma=0.04"}), Catch::Contains("block > 0"));
  CHECK_THAT(message({"noise.sigma=0.04", "sampling.type=ess"}), Catch::Contains("fps with block > 0"));
  CHECK_THAT(message({"noise.sigma=0.04", "method=bilateral"}), Catch::Contains("no bounded reach"));
  CHECK_THAT(message({"noise.sigma=0.04", "sampling.block=2"}), Catch::Contains("descriptor_scale"));
  CHECK_THAT(message({"noise.sigma=0.04", "sampling.block=2", "pilot.neighbourhood=knn", "pilot.scales=1"}),
             Catch::Contains("knn"));
  CHECK_THAT(message({"noise.sigma=0.04", "pilot.type=pcsd"}), Catch::Contains("pcsd pilot"));
  CHECK_THAT(message({"noise.sigma=0.04", "sampling.block=2", "similarity.descriptor_scale=window", "sampling.count=50"}),
             Catch::Contains("coverage mode"));
}

TEST_CASE("a spilled cloud gives back its points and normals, across the file's pieces", "[pipeline][tiled]") {
  // Just over 2^16 points: the file is read in pieces of 2^16.
  const std::size_t n = (std::size_t{1} << 16) + 5;
  Cloud cloud;
  cloud.points.resize(n), cloud.normals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i);
    cloud.points[i] = Vec3(x, -x, 0.5 * x), cloud.normals[i] = Vec3(0, 0, x);
  }
  const SpilledCloud spilled(cloud, std::filesystem::temp_directory_path());
  CHECK(spilled.size() == n);
  const std::vector<Index> some{0, 7, (1u << 16) - 1, 1u << 16, static_cast<Index>(n - 1)};
  const Cloud back = spilled.gather(some);
  REQUIRE(back.size() == some.size());
  REQUIRE(back.normals.size() == some.size());
  for (std::size_t k = 0; k < some.size(); ++k) {
    CHECK(back.points[k] == cloud.points[some[k]]);
    CHECK(back.normals[k] == cloud.normals[some[k]]);
  }
  const Points range = spilled.read(n - 3, n);
  REQUIRE(range.size() == 3);
  CHECK(range[2] == cloud.points[n - 1]);
  CHECK_THROWS_AS(SpilledCloud(cloud, "/nonexistent-folder"), InputError);
}

TEST_CASE("a cloud that lists points more than once runs on each point once, whole or tiled", "[pipeline][tiled]") {
  // Two exports of one scan concatenated: every copy carries the same noise as its original. Run as
  // given, each copy would be the other's nearest neighbour (the σ estimate's fits pass through it).
  const Cloud once{test::noisy(tube(std::getenv("PCSD_TEST_QUICK") ? 1500 : 3000, 31), 0.04, 32), {}};
  Cloud listed = once;
  Rng rng(33);
  std::vector<Index> again(once.size());
  for (std::size_t i = 0; i < again.size(); ++i) again[i] = static_cast<Index>(i);
  for (std::size_t i = again.size() - 1; i > 0; --i) std::swap(again[i], again[rng.below(i + 1)]);
  for (const Index i : again) listed.points.push_back(once.points[i]);
  // And 100 of its points a third time, as float32 stores them (off by up to 2·10⁻⁶ here); inside the
  // tube's ends and rim, so that the box, and with it every other digit of the run, stays the same.
  std::vector<Index> third;
  for (std::size_t i = 0; i < once.size() && third.size() < 100; ++i) {
    const Vec3& x = once.points[i];
    if (x.x() > 5.0 && x.x() < 35.0 && std::abs(x.y()) < 0.5 && std::abs(x.z()) < 0.5) third.push_back(static_cast<Index>(i));
  }
  REQUIRE(third.size() == 100);
  for (const Index i : third) {
    const Vec3& x = once.points[i];
    listed.points.emplace_back(static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z()));
  }
  const RunConfig config = tiled_config({});  // σ estimated
  const Points expected = denoise(config, once, 2, nullptr);
  RunSummary summary;
  std::vector<std::size_t> stage_sizes;
  const Points whole = denoise(config, listed, 2, &summary,
                               [&](const std::string&, const Points& estimate) { stage_sizes.push_back(estimate.size()); });
  INFO(summary.to_text());
  CHECK(std::get<long long>(*summary.find("points_repeated")) == static_cast<long long>(once.size() + 100));
  REQUIRE(whole.size() == listed.size());
  CHECK(!stage_sizes.empty());  // the stages' estimates
  for (const std::size_t n : stage_sizes) CHECK(n == listed.size());
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < once.size(); ++i) wrong += whole[i] != expected[i];
  for (std::size_t k = 0; k < once.size(); ++k) wrong += whole[once.size() + k] != expected[again[k]];
  for (std::size_t k = 0; k < third.size(); ++k) wrong += whole[2 * once.size() + k] != expected[third[k]];
  CHECK(wrong == 0);
  const Points tiled = denoise(config, listed, 2, nullptr, {}, {}, tile_settings(6.0, 0.0, 1, std::filesystem::temp_directory_path()));
  CHECK(differing(tiled, whole) == 0);
}
