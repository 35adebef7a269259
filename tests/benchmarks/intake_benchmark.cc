// Mesh intake speed: BuildIntakeMesh on a closed, clean tube of n triangles
// (the common case), on the same tube with a flipped face every 1000
// and a duplicate every 10000 (the repair paths), and on the clean tube with
// vertex and face ids shuffled (intake renumbers it for locality;
// BM_LocalityOrder times that renumbering alone).
//
//   build/bench/intake_benchmark
//   GLIBC_TUNABLES=glibc.malloc.hugetlb=1 build/bench/intake_benchmark
//
// The second line uses huge pages for malloc; on the development VM page
// faults on fresh memory otherwise cost more than the work itself.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "core/locality_order.h"
#include "core/mesh_intake.h"
#include "tests/benchmarks/bench_util.h"

namespace ridgeline {
namespace {

// A tube of `around` x `along` quads (two triangles each), closed around.
MeshArrays Tube(int triangles, bool defects) {
  const int around = 1000;
  const int along = triangles / (2 * around);
  MeshArrays m;
  for (int j = 0; j <= along; ++j) {
    for (int i = 0; i < around; ++i) {
      m.positions.push_back(
          {double(i), double(j), double((i * 7 + j * 3) % 5) * 0.01});
    }
  }
  for (uint32_t j = 0; j < uint32_t(along); ++j) {
    for (uint32_t i = 0; i < uint32_t(around); ++i) {
      const uint32_t a = j * around + i, b = j * around + (i + 1) % around;
      const uint32_t c = (j + 1) * around + (i + 1) % around,
                     d = (j + 1) * around + i;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  }
  if (defects) {
    for (size_t f = 0; f < m.triangles.size(); f += 1000) {
      std::swap(m.triangles[f][1], m.triangles[f][2]);
    }
    const size_t n = m.triangles.size();
    for (size_t f = 0; f < n; f += 10000) m.triangles.push_back(m.triangles[f]);
  }
  return m;
}

void BM_BuildIntakeMesh(benchmark::State& state) {
  MeshArrays mesh = Tube(static_cast<int>(state.range(0)), state.range(1) == 1);
  if (state.range(1) == 2) mesh = Shuffled(mesh, 1);
  for (auto _ : state) {
    auto intake = BuildIntakeMesh(mesh);
    benchmark::DoNotOptimize(intake);
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<int64_t>(mesh.triangles.size()));
}
BENCHMARK(BM_BuildIntakeMesh)
    ->ArgNames({"triangles",
                "order"})  // order: 0 clean, 1 defects, 2 shuffled.
    ->Args({100000, 0})
    ->Args({1000000, 0})
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond);

void BM_LocalityOrder(benchmark::State& state) {
  const MeshArrays mesh =
      Shuffled(Tube(static_cast<int>(state.range(0)), false), 1);
  for (auto _ : state) {
    const LocalityOrder order = ComputeLocalityOrder(mesh);
    const MeshArrays local = Renumber(mesh, order, {0, 0, 0});
    benchmark::DoNotOptimize(local);
  }
}
BENCHMARK(BM_LocalityOrder)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ridgeline

BENCHMARK_MAIN();
