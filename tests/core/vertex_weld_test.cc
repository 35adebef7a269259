#include "core/vertex_weld.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/hash_flood.h"

namespace ridgeline {
namespace {

using Tri = std::array<uint32_t, 3>;

TEST(VertexWeldTest, ZeroToleranceMergesBitIdenticalOnly) {
  MeshArrays m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {1e-300, 0, 0}, {-0.0, 0, 0}};
  m.triangles = {{0, 1, 2}, {3, 4, 2}};
  const std::vector<uint32_t> map = WeldVertices(m, 0);
  EXPECT_EQ(map, (std::vector<uint32_t>{0, 1, 0, 2, 3}));
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.triangles, (std::vector<Tri>{{0, 1, 0}, {2, 3, 0}}));
}

TEST(VertexWeldTest, ToleranceIsRelativeToTheExtent) {
  MeshArrays m;
  // Extent 1000: tolerance 1e-9 * 1000 = 1e-6.
  m.positions = {{0, 0, 0},
                 {1000, 0, 0},
                 {0, 0.5e-6, 0},
                 {0, 0, 2e-6},
                 {1000, 0, -0.9e-6}};
  m.triangles = {{0, 1, 2}, {3, 4, 2}};
  const std::vector<uint32_t> map = WeldVertices(m, 1e-9);
  EXPECT_EQ(map, (std::vector<uint32_t>{0, 1, 0, 2, 1}));
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[2], (std::array<double, 3>{0, 0, 2e-6}));
  EXPECT_EQ(m.triangles, (std::vector<Tri>{{0, 1, 0}, {2, 1, 0}}));
}

TEST(VertexWeldTest, ChainsDoNotDriftPastTheRepresentative) {
  MeshArrays m;
  m.positions = {{0, 0, 0}, {10, 0, 0}, {0.008, 0, 0}, {0.016, 0, 0}};
  m.triangles = {{0, 1, 2}, {1, 2, 3}};
  // Tolerance 0.01: vertex 2 joins 0; vertex 3 is 0.016 from 0 (too far)
  // and is not compared with 2, which is no representative.
  const std::vector<uint32_t> map = WeldVertices(m, 1e-3);
  EXPECT_EQ(map, (std::vector<uint32_t>{0, 1, 0, 2}));
}

TEST(VertexWeldTest, JoinsTheLowestRepresentativeAcrossCells) {
  MeshArrays m;
  // Two representatives 0.015 apart; the last point is within 0.01 of both.
  m.positions = {{0.0149, 0, 0}, {-0.0001, 0, 0}, {10, 0, 0}, {0.007, 0, 0}};
  m.triangles = {{0, 1, 2}, {1, 2, 3}};
  const std::vector<uint32_t> map = WeldVertices(m, 1e-3);
  EXPECT_EQ(map, (std::vector<uint32_t>{0, 1, 2, 0}));
}

TEST(VertexWeldTest, OutOfRangeIndicesStayOutOfRange) {
  MeshArrays m;
  m.positions = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  m.triangles = {{0, 1, 9}};
  WeldVertices(m, 0);
  EXPECT_EQ(m.positions.size(), 2u);
  EXPECT_GE(m.triangles[0][2], 2u);
}

// Comparisons a sort and lookups of n keys may make: a small multiple of
// n log2 n. A hash flood or any quadratic scan is far above it.
int64_t NLogNBudget(int64_t n, int64_t lookups_per_point) {
  const int64_t log2n = static_cast<int64_t>(std::ceil(std::log2(n))) + 1;
  return 3 * n * log2n + lookups_per_point * n * log2n;
}

TEST(VertexWeldTest, HashFloodedPositionsCostNLogNExact) {
  constexpr int kPoints = 80'000;
  MeshArrays m;
  m.positions = OneBucketFlood(kPoints);
  WeldCost cost;
  WeldVertices(m, 0, &cost);
  EXPECT_EQ(m.positions.size(), static_cast<size_t>(kPoints));
  EXPECT_LE(cost.key_comparisons, NLogNBudget(kPoints, 0));
  EXPECT_EQ(cost.distance_tests, 0);
}

TEST(VertexWeldTest, DenseClustersCostNLogNWithTolerance) {
  // 40k points packed into a few cells of one tolerance: each joins a
  // representative after measuring a handful of them.
  constexpr int kPoints = 40'000;
  MeshArrays m;
  for (int i = 0; i < kPoints; ++i) {
    const double t = 1e-3 * (i % 997) / 997.0;
    m.positions.push_back({t, 1e-3 * (i % 13) / 13.0, 1e-3 * (i % 7) / 7.0});
  }
  m.positions.push_back({1, 1, 1});  // Extent 1: tolerance 1e-3.
  WeldCost cost;
  WeldVertices(m, 1e-3, &cost);
  EXPECT_LT(m.positions.size(), 100u);
  EXPECT_LE(cost.key_comparisons, NLogNBudget(kPoints + 1, 27));
  EXPECT_LE(cost.distance_tests, int64_t{27} * 8 * (kPoints + 1));
}

}  // namespace
}  // namespace ridgeline
