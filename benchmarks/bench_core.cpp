// Google Benchmark of the building blocks: kd-tree, point-to-mesh distance, MLS.
// Run: build/pcsd_bench [--benchmark_format=json]; data is built outside the timed loops.
#include "pcsd/baselines/mls.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/metrics/mesh_distance.hpp"
#include "support/shapes.hpp"

#include <benchmark/benchmark.h>

using namespace pcsd;

static void BM_KdTreeBuild(benchmark::State& state) {
  const Points p = test::sphere(static_cast<std::size_t>(state.range(0)), 1.0, 1);
  for (auto _ : state) {
    KdTree tree(p);
    benchmark::DoNotOptimize(&tree);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_KdTreeBuild)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);

static void BM_KdTreeKnn16(benchmark::State& state) {
  const Points p = test::sphere(static_cast<std::size_t>(state.range(0)), 1.0, 1);
  const KdTree tree(p);
  std::vector<Neighbor> nn;
  std::size_t i = 0;
  for (auto _ : state) {
    tree.knn(p[i++ % p.size()], 16, nn);
    benchmark::DoNotOptimize(nn.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_KdTreeKnn16)->RangeMultiplier(10)->Range(1000, 1000000);

static void BM_MeshDistance(benchmark::State& state) {
  const int rings = static_cast<int>(state.range(0));
  const Mesh m = test::uv_sphere(rings, 2 * rings, 1.0);
  const MeshDistance bvh(m);
  const Points q = test::noisy(test::sphere(10000, 1.0, 2), 0.02, 3);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(bvh.closest(q[i++ % q.size()]).dist2);
  state.counters["triangles"] = static_cast<double>(bvh.triangle_count());
}
BENCHMARK(BM_MeshDistance)->RangeMultiplier(4)->Range(16, 1024);

static void BM_Mls(benchmark::State& state) {
  const Points p = test::noisy(test::sphere(static_cast<std::size_t>(state.range(0)), 1.0, 1), 0.01, 2);
  const MlsDenoiser mls(MlsDenoiser::Params{});
  RunContext ctx;
  ctx.threads = 1;
  for (auto _ : state) benchmark::DoNotOptimize(mls.denoise(Cloud{p, {}}, ctx).data());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Mls)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond);
