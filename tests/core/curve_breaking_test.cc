// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/curve_breaking.h"

#include <cmath>

#include "core/angles.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;

const UrlThresholds kEdgeAngle{80 * kRadPerDeg, 15 * kRadPerDeg, 2};

GrownCurve Chain(const TriMesh& mesh, const std::vector<int>& vertices) {
  GrownCurve c;
  c.vertices = vertices;
  for (size_t i = 0; i + 1 < vertices.size(); ++i) {
    c.edges.push_back(EdgeBetween(mesh, vertices[i], vertices[i + 1]));
  }
  c.closed = vertices.size() > 3 && vertices.front() == vertices.back();
  return c;
}

TEST(BreakAtStrongVerticesTest, SquareRimBreaksAtItsFourCorners) {
  // The rim of a 2 x 2 grid: 8 edges, turning 90 degrees at 4 corners.
  const TriMesh mesh =
      ToTriMesh(HeightFieldMesh([](double, double) { return 0.0; }, 2));
  // Grid ids j * 3 + i; rim in order, starting mid-side so that no corner
  // is at the chain's start.
  const GrownCurve rim = Chain(mesh, {1, 2, 5, 8, 7, 6, 3, 0, 1});
  ASSERT_TRUE(rim.closed);
  const std::vector<Subcurve> s = BreakAtStrongVertices(mesh, rim, kEdgeAngle);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_THAT(s[0].vertices, ElementsAre(2, 5, 8));
  EXPECT_THAT(s[1].vertices, ElementsAre(8, 7, 6));
  EXPECT_THAT(s[2].vertices, ElementsAre(6, 3, 0));
  EXPECT_THAT(s[3].vertices, ElementsAre(0, 1, 2));
  for (const Subcurve& x : s) {
    EXPECT_FALSE(x.closed);
    EXPECT_EQ(x.edges.size(), 2u);
    EXPECT_TRUE(x.corner_front && x.corner_back);  // 90-degree turns.
  }
}

TEST(BreakAtStrongVerticesTest, SmoothLoopStaysOneClosedSubcurve) {
  const TriMesh mesh = ToTriMesh(DiskMesh(16));  // Turns 22.5 deg everywhere.
  std::vector<int> loop;
  for (int i = 1; i <= 16; ++i) loop.push_back(i);
  loop.push_back(1);
  const std::vector<Subcurve> s =
      BreakAtStrongVertices(mesh, Chain(mesh, loop), kEdgeAngle);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].closed);
  EXPECT_EQ(s[0].edges.size(), 16u);
  EXPECT_EQ(s[0].vertices.front(), s[0].vertices.back());
}

TEST(BreakAtStrongVerticesTest, OpenChainKeepsItsEndsAndBreaksInside) {
  const TriMesh mesh =
      ToTriMesh(HeightFieldMesh([](double, double) { return 0.0; }, 3));
  // ids j * 4 + i: along the bottom row, then up the right side.
  const std::vector<Subcurve> s =
      BreakAtStrongVertices(mesh, Chain(mesh, {0, 1, 2, 3, 7, 11}), kEdgeAngle);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_THAT(s[0].vertices, ElementsAre(0, 1, 2, 3));
  EXPECT_THAT(s[1].vertices, ElementsAre(3, 7, 11));
}

}  // namespace
}  // namespace ridgeline
