// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/feature_topology.h"

#include <cmath>

#include "core/angles.h"
#include "core/measures.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;

const UrlThresholds kDefect{80 * kRadPerDeg, 20 * kRadPerDeg, 3};
const UrlThresholds kEdgeAngle{80 * kRadPerDeg, 15 * kRadPerDeg, 2};

// Runs the stage with every edge of face angle >= 40 deg as a feature.
FeatureTopology TopologyOfSharpEdges(const TriMesh& mesh,
                                     std::vector<uint8_t> subcurve_end = {}) {
  const auto m = ComputeMeasures(mesh, {});
  std::vector<int> edges;
  for (size_t e = 0; e < mesh.n_edges(); ++e) {
    if (m->face_angle[e] >= 40 * kRadPerDeg)
      edges.push_back(static_cast<int>(e));
  }
  AngleDefectStrength strength(mesh, m->angle_defect, kDefect);
  return BuildFeatureTopology(mesh, edges, m->angle_defect, strength, kDefect,
                              kEdgeAngle, subcurve_end);
}

TEST(FeatureTopologyTest, CubeHasTwelveLinksAndEightRankThreeJunctions) {
  const TriMesh mesh = ToTriMesh(CubeMesh(3));
  const FeatureTopology t = TopologyOfSharpEdges(mesh);
  ASSERT_EQ(t.corners.size(), 8u);
  for (const MeshCorner& c : t.corners) {
    EXPECT_EQ(c.rank, 3);
    EXPECT_EQ(c.kind, CornerKind::kJunction);
  }
  ASSERT_EQ(t.curves.size(), 12u);
  for (const MeshCurve& c : t.curves) {
    EXPECT_FALSE(c.closed);
    EXPECT_EQ(c.vertices.size(), 4u);  // 3 edges per ridge.
  }
}

TEST(FeatureTopologyTest, SmoothLoopIsOneClosedCurveWithNoCorner) {
  const TriMesh mesh = ToTriMesh(DiskMesh(16));
  std::vector<uint8_t> ends(mesh.n_vertices(), 0);
  ends[5] = 1;  // Pretend two subcurves met there: it merges.
  const FeatureTopology t = TopologyOfSharpEdges(mesh, ends);
  EXPECT_TRUE(t.corners.empty());
  ASSERT_EQ(t.curves.size(), 1u);
  EXPECT_TRUE(t.curves[0].closed);
  EXPECT_EQ(t.curves[0].vertices.size(), 16u);
  EXPECT_EQ(t.merges, 1);
}

TEST(FeatureTopologyTest, SquareRimTurnsAtItsCorners) {
  const TriMesh mesh =
      ToTriMesh(HeightFieldMesh([](double, double) { return 0.0; }, 4));
  const FeatureTopology t = TopologyOfSharpEdges(mesh);
  ASSERT_EQ(t.corners.size(), 4u);
  for (const MeshCorner& c : t.corners) {
    EXPECT_EQ(c.rank, 2);
    EXPECT_EQ(c.kind, CornerKind::kTurn);
  }
  ASSERT_EQ(t.curves.size(), 4u);
  for (const MeshCurve& c : t.curves) EXPECT_EQ(c.vertices.size(), 5u);
}

TEST(FeatureTopologyTest, PathEndingInFlatSurfaceHasOpenEnds) {
  const TriMesh mesh =
      ToTriMesh(HeightFieldMesh([](double, double) { return 0.0; }, 6));
  const auto m = ComputeMeasures(mesh, {});
  auto id = [](int i, int j) { return j * 7 + i; };
  const std::vector<int> path = {EdgeBetween(mesh, id(2, 3), id(3, 3)),
                                 EdgeBetween(mesh, id(3, 3), id(4, 3))};
  AngleDefectStrength strength(mesh, m->angle_defect, kDefect);
  const FeatureTopology t = BuildFeatureTopology(
      mesh, path, m->angle_defect, strength, kDefect, kEdgeAngle, {});
  // The grid's four corners (defect pi/2, no feature edge) are tips.
  ASSERT_EQ(t.corners.size(), 6u);
  for (const MeshCorner& c : t.corners) {
    if (c.vertex == id(2, 3) || c.vertex == id(4, 3)) {
      EXPECT_EQ(c.rank, -1);
      EXPECT_EQ(c.kind, CornerKind::kOpenEnd);
    } else {
      EXPECT_EQ(c.rank, 0);
      EXPECT_EQ(c.kind, CornerKind::kTip);
    }
  }
  ASSERT_EQ(t.curves.size(), 1u);
  EXPECT_THAT(t.curves[0].vertices, ElementsAre(id(2, 3), id(3, 3), id(4, 3)));
}

TEST(FeatureTopologyTest, ConeApexIsATipAndTheRimALoop) {
  const TriMesh mesh =
      ToTriMesh(ConeMesh(32, std::sqrt(3.0)));  // 30 deg half angle.
  const FeatureTopology t = TopologyOfSharpEdges(mesh);
  ASSERT_EQ(t.corners.size(), 1u);
  EXPECT_EQ(t.corners[0].vertex, 0);
  EXPECT_EQ(t.corners[0].rank, 0);
  EXPECT_EQ(t.corners[0].kind, CornerKind::kTip);
  ASSERT_EQ(t.curves.size(), 1u);
  EXPECT_TRUE(t.curves[0].closed);
  EXPECT_EQ(t.curves[0].vertices.size(), 32u);
}

}  // namespace
}  // namespace ridgeline
