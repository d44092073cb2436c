// Google Benchmark of every registered stage variant and of the whole pipeline.
//   build/pcsd_bench --benchmark_filter=Laplacian --benchmark_format=json > laplacians.json
// Benchmarks are registered at start-up by looping over the registries, so a variant registered
// before main() runs is benchmarked too. Data is built outside the timed loops.
#include "pcsd/aggregation/aggregation.hpp"
#include "pcsd/core/allocator.hpp"
#include "pcsd/core/parallel.hpp"
#include "pcsd/core/random.hpp"
#include "pcsd/core/registry.hpp"
#include "pcsd/laplacian/spectral_basis.hpp"
#include "pcsd/pipeline/builtins.hpp"
#include "pcsd/pipeline/run_config.hpp"
#include "pcsd/shrinkage/shrinkage.hpp"
#include "pcsd/similarity/patch_matcher.hpp"
#include "support/shapes.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

using namespace pcsd;

namespace {

const YAML::Node kDefaults(YAML::NodeType::Map);

/// A curved patch of n points over the unit disc.
Points curved_patch(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  Points p;
  while (p.size() < n) {
    const double x = 2 * rng.uniform() - 1, y = 2 * rng.uniform() - 1;
    if (x * x + y * y <= 1) p.emplace_back(x, y, 0.3 * x * x - 0.2 * y * y + 0.15 * x * y);
  }
  return p;
}

void matcher(benchmark::State& state, const std::string& name) {
  // A reference patch and a resampled, rotated, noisy copy: the pair the pipeline aligns ~10⁵ times.
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  Points cloud = curved_patch(n, 1);
  const Eigen::AngleAxisd rot(0.3, Vec3(1, 2, 3).normalized());
  Rng rng(2);
  for (const Vec3& x : curved_patch(n, 3)) cloud.push_back(rot * x + Vec3(5, 0, 0) + 0.01 * rng.normal3());
  std::vector<Index> ri, ci;
  for (Index i = 0; i < n; ++i) ri.push_back(i), ci.push_back(static_cast<Index>(n) + i);
  const auto m = registry<PatchMatcher>().create(name, kDefaults);
  const KdTree tree(cloud);
  const auto model = m->prepare_cloud(cloud, tree, 0.01, 1);
  const auto ref = m->prepare(*model, ri);
  for (auto _ : state) benchmark::DoNotOptimize(m->align(*model, *ref, ci, 1e300).distance);
}

void laplacian(benchmark::State& state, const std::string& name) {
  // A collaborative patch of n points (16 overlapping noisy copies of a patch), K = 30 eigenvectors.
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const Points base = test::noisy(curved_patch(n / 16, 4), 0.01, 5);
  Eigen::Matrix3Xd pts(3, static_cast<Eigen::Index>(16 * (n / 16)));
  Rng rng(6);
  for (Eigen::Index c = 0; c < pts.cols(); ++c)
    pts.col(c) = base[static_cast<std::size_t>(c) % base.size()] + 0.003 * rng.normal3();
  const auto lap = registry<Laplacian>().create(name, kDefaults);
  const SpectralSettings settings;
  for (auto _ : state) benchmark::DoNotOptimize(spectral_basis(lap->build(pts), settings).eigenvalues.data());
  state.counters["points"] = static_cast<double>(pts.cols());
}

void eigensolver(benchmark::State& state, bool dense) {
  // The two eigensolvers of spectral_basis on n noisy samples of a curved patch (the aligned members of a
  // group are samples of one surface), K eigenvectors: where they cost the same sets
  // laplacian.dense_per_eigenvector.
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const Points p = test::noisy(curved_patch(n, 4), 0.01, 5);
  const LaplacianOperator op = registry<Laplacian>().create("knn_graph", kDefaults)->build(as_matrix(p));
  SpectralSettings settings;
  settings.eigenvectors = static_cast<int>(state.range(1));
  settings.dense_per_eigenvector = dense ? 1e9 : 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(spectral_basis(op, settings).eigenvalues.data());
}

void shrinkage(benchmark::State& state, const std::string& name) {
  Rng rng(7);
  Eigen::VectorXd c(100), oracle(100);
  for (int k = 0; k < 100; ++k) c(k) = rng.normal(), oracle(k) = rng.normal();
  const auto s = registry<Shrinkage>().create(name, kDefaults);
  const Eigen::VectorXd sigma = Eigen::VectorXd::Constant(100, 0.5);
  for (auto _ : state) benchmark::DoNotOptimize(s->apply(c, &oracle, sigma).data());
}

void aggregation(benchmark::State& state, const std::string& name) {
  Rng rng(8);
  std::vector<EstimateInfo> infos(10000);
  for (auto& e : infos) {
    e.distance_to_centre = rng.uniform(), e.patch_radius = 0.5, e.quality_normal = rng.uniform();
    e.quality_product = rng.uniform(), e.density = 1 + 10 * rng.uniform(), e.in_reference = rng.uniform() < 0.5;
  }
  const auto a = registry<Aggregation>().create(name, kDefaults);
  for (auto _ : state) {
    double sum = 0.0;
    for (const auto& e : infos) sum += a->weight(e);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(infos.size()));
}

void pipeline(benchmark::State& state) {
  // The default configuration on a noisy sphere of n points (σ = 0.5% of its diameter), all threads.
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const Points noisy = test::noisy(test::sphere(n, 1.0, 9), 0.01, 10);
  const RunConfig config = RunConfig::load(std::string(PCSD_SOURCE_DIR) + "/configs/default.yaml", {"noise.sigma=0.01"});
  for (auto _ : state) benchmark::DoNotOptimize(denoise(config, Cloud{noisy, {}}, default_thread_count(), nullptr).data());
  state.counters["points"] = static_cast<double>(n);
}

}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory();
  register_builtins();
  for (const std::string& name : registry<PatchMatcher>().names())
    benchmark::RegisterBenchmark(("Matcher/" + name).c_str(), matcher, name)->Arg(20)->Arg(60)->Unit(benchmark::kMicrosecond);
  for (const std::string& name : registry<Laplacian>().names())
    benchmark::RegisterBenchmark(("Laplacian/" + name).c_str(), laplacian, name)
        ->Arg(200)->Arg(500)->Arg(1000)->Arg(2000)->Arg(4000)->Unit(benchmark::kMillisecond);
  for (const bool dense : {true, false})
    benchmark::RegisterBenchmark(dense ? "Eigensolver/dense" : "Eigensolver/shift_invert", eigensolver, dense)
        ->ArgsProduct({{48, 64, 96, 128, 160, 192, 256}, {10, 30, 60}})
        ->Unit(benchmark::kMillisecond);
  for (const std::string& name : registry<Shrinkage>().names())
    benchmark::RegisterBenchmark(("Shrinkage/" + name).c_str(), shrinkage, name);
  for (const std::string& name : registry<Aggregation>().names())
    benchmark::RegisterBenchmark(("Aggregation/" + name).c_str(), aggregation, name);
  benchmark::RegisterBenchmark("Pipeline/default", pipeline)
      ->Arg(10000)->Arg(30000)->Arg(100000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
