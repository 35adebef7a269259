// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/corner_bridges.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/measures.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

int VertexAt(const TriMesh& mesh, double x, double y, double z) {
  for (auto v : mesh.vertices()) {
    if ((mesh.point(v) - TriMesh::Point(x, y, z)).norm() < 1e-9) {
      return v.idx();
    }
  }
  return -1;
}

// A cube of one quad a side: its 12 edges are the kept curves, with
// crease angle `curve_deg`; the bottom face's diagonal, from corner
// (0, 0, 0) to corner (1, 1, 0), reads `bridge_deg`; every other edge 0.
struct Corners {
  TriMesh mesh = ToTriMesh(CubeMesh(1));
  std::vector<double> crease;
  std::vector<uint8_t> feature;
  int diagonal = -1;

  Corners(double curve_deg, double bridge_deg) {
    const auto m = ComputeMeasures(mesh, {});
    crease.assign(mesh.n_edges(), 0);
    feature.assign(mesh.n_edges(), 0);
    for (size_t e = 0; e < mesh.n_edges(); ++e) {
      if (m->face_angle[e] > 80 * kRadPerDeg) {
        crease[e] = curve_deg * kRadPerDeg;
        feature[e] = 1;
      }
    }
    diagonal =
        EdgeBetween(mesh, VertexAt(mesh, 0, 0, 0), VertexAt(mesh, 1, 1, 0));
    crease[diagonal] = bridge_deg * kRadPerDeg;
  }
  std::vector<int> Bridges(const std::vector<uint8_t>* noisy = nullptr) const {
    return CornerBridgeEdges(mesh, crease, feature, noisy);
  }
  // The cube edge from (x0, y0, z0) to (x1, y1, z1) neither kept nor sharp.
  void Unkeep(double x0, double y0, double z0, double x1, double y1,
              double z1) {
    const int e = EdgeBetween(mesh, VertexAt(mesh, x0, y0, z0),
                              VertexAt(mesh, x1, y1, z1));
    feature[e] = 0;
    crease[e] = 0;
  }
};

TEST(CornerBridgesTest, AnEdgeBetweenTwoCornersIsABridge) {
  const Corners c(60, 35);
  ASSERT_GE(c.diagonal, 0);
  EXPECT_THAT(c.Bridges(), ElementsAre(c.diagonal));
}

TEST(CornerBridgesTest, ARankTwoEndCountsWhereTheCurvesTurn) {
  Corners c(60, 35);
  // (0, 0, 0) keeps the x and y edges: they turn by 90 degrees there.
  c.Unkeep(0, 0, 0, 0, 0, 1);
  EXPECT_THAT(c.Bridges(), ElementsAre(c.diagonal));
  // (1, 1, 0) keeps one edge: an open end, no corner.
  c.Unkeep(1, 1, 0, 1, 1, 1);
  c.Unkeep(1, 1, 0, 1, 0, 0);
  EXPECT_THAT(c.Bridges(), IsEmpty());
}

TEST(CornerBridgesTest, AShallowOrWeakEdgeIsNoBridge) {
  EXPECT_THAT(Corners(60, kBridgeMinDeg - 1).Bridges(), IsEmpty());
  // Less than half as sharp as the curves it would join.
  EXPECT_THAT(Corners(90, 40).Bridges(), IsEmpty());
  EXPECT_THAT(Corners(90, 46).Bridges(), ElementsAre(Corners(90, 46).diagonal));
}

TEST(CornerBridgesTest, ANoisyEndIsNoCorner) {
  const Corners c(60, 35);
  std::vector<uint8_t> noisy(c.mesh.n_vertices(), 0);
  noisy[VertexAt(c.mesh, 1, 1, 0)] = 1;
  EXPECT_THAT(c.Bridges(&noisy), IsEmpty());
}

TEST(CornerBridgesTest, AnEdgeContinuingAKeptCurveIsNoBridge) {
  // CubeMesh(2): at (0.5, 0, 0), the middle of the bottom front ridge, two
  // kept edges go up the front and in across the bottom; the ridge's far
  // half, to the corner (1, 0, 0), is unkept but sharp.
  const TriMesh mesh = ToTriMesh(CubeMesh(2));
  const auto m = ComputeMeasures(mesh, {});
  std::vector<double> crease(mesh.n_edges(), 0);
  std::vector<uint8_t> feature(mesh.n_edges(), 0);
  for (size_t e = 0; e < mesh.n_edges(); ++e) {
    if (m->face_angle[e] > 80 * kRadPerDeg) {
      crease[e] = 60 * kRadPerDeg;
      feature[e] = 1;
    }
  }
  const int mid = VertexAt(mesh, 0.5, 0, 0);
  const int far_half = EdgeBetween(mesh, mid, VertexAt(mesh, 1, 0, 0));
  const int near_half = EdgeBetween(mesh, mid, VertexAt(mesh, 0, 0, 0));
  feature[far_half] = 0;
  feature[EdgeBetween(mesh, mid, VertexAt(mesh, 0.5, 0.5, 0))] = 1;
  feature[EdgeBetween(mesh, mid, VertexAt(mesh, 0.5, 0, 0.5))] = 1;
  // The far half goes on straight from the near half: it continues a kept
  // curve, it does not join two.
  EXPECT_THAT(CornerBridgeEdges(mesh, crease, feature, nullptr), IsEmpty());
  // Without the near half, the far half leaves the two kept edges at
  // (0.5, 0, 0) square (a corner) and ends at the cube's corner: a bridge.
  feature[near_half] = 0;
  crease[near_half] = 0;
  EXPECT_THAT(CornerBridgeEdges(mesh, crease, feature, nullptr),
              ElementsAre(far_half));
}

// gmsh halves a corner patch's edges: two edges through a vertex on no
// curve, going on straight, are one bridge.
TEST(CornerBridgesTest, TwoEdgesThroughACleanVertexAreOneBridge) {
  // CubeMesh(2), every cube edge kept but the bottom front ridge, which
  // reads 60 degrees, from corner (0, 0, 0) through (0.5, 0, 0) to (1, 0, 0).
  const TriMesh mesh = ToTriMesh(CubeMesh(2));
  const auto m = ComputeMeasures(mesh, {});
  std::vector<double> crease(mesh.n_edges(), 0);
  std::vector<uint8_t> feature(mesh.n_edges(), 0);
  for (size_t e = 0; e < mesh.n_edges(); ++e) {
    if (m->face_angle[e] > 80 * kRadPerDeg) {
      crease[e] = 60 * kRadPerDeg;
      feature[e] = 1;
    }
  }
  const int mid = VertexAt(mesh, 0.5, 0, 0);
  const int near_half = EdgeBetween(mesh, mid, VertexAt(mesh, 0, 0, 0));
  const int far_half = EdgeBetween(mesh, mid, VertexAt(mesh, 1, 0, 0));
  feature[near_half] = feature[far_half] = 0;
  std::vector<int> both = {near_half, far_half};
  std::sort(both.begin(), both.end());
  EXPECT_EQ(CornerBridgeEdges(mesh, crease, feature, nullptr), both);
  // A third sharp edge at the middle vertex: a crossing, not a bridge.
  crease[EdgeBetween(mesh, mid, VertexAt(mesh, 0.5, 0.5, 0))] = 60 * kRadPerDeg;
  EXPECT_THAT(CornerBridgeEdges(mesh, crease, feature, nullptr), IsEmpty());
}

}  // namespace
}  // namespace ridgeline
