#include "core/vertex_weld.h"

#include <cstdint>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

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
  m.positions = {{0, 0, 0}, {1000, 0, 0}, {0, 0.5e-6, 0}, {0, 0, 2e-6},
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

}  // namespace
}  // namespace ridgeline
