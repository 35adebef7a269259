// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/corner_connectors.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/detect.h"
#include "core/measures.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

// A block with a gable roof swept along z: slopes of `left` and `right`
// degrees meet in a ridge of left + right degrees, one mesh edge long
// (PrismMesh: vertices 3 and 8 are its ends).
MeshArrays RoofBlock(double left, double right) {
  const double apex_x = 25;
  const double h_left = apex_x * std::tan(left * kRadPerDeg);
  const double run_right = h_left / std::tan(right * kRadPerDeg);
  return PrismMesh({{0, 0},
                    {apex_x + run_right, 0},
                    {apex_x + run_right, 20},
                    {apex_x, 20 + h_left},
                    {0, 20}},
                   30);
}

// The connectors found when every edge of 40 degrees or more is a feature.
std::vector<int> Connectors(const TriMesh& mesh) {
  const auto m = ComputeMeasures(mesh, {});
  std::vector<int> edges;
  for (size_t e = 0; e < mesh.n_edges(); ++e) {
    if (m->face_angle[e] >= kFace.upper_rad) edges.push_back(int(e));
  }
  return CornerConnectorEdges(mesh, m->face_angle, m->face_normal,
                              m->angle_defect, kFace, edges, nullptr);
}

TEST(CornerConnectorsTest, ARoofRidgeOneEdgeLongJoinsTheGableApexes) {
  const TriMesh mesh = ToTriMesh(RoofBlock(12, 10));
  EXPECT_THAT(Connectors(mesh), ElementsAre(EdgeBetween(mesh, 3, 8)));
}

// Split 1-to-4, the ridge is two halves through a line point: both found.
TEST(CornerConnectorsTest, TheSplitRidgeIsFoundAsBothHalves) {
  const MeshArrays whole = RoofBlock(12, 10);
  const SubdividedMesh split = MidpointSubdivide(whole);
  const TriMesh mesh = ToTriMesh(split.mesh);
  const int mid = static_cast<int>(split.midpoint.at(VertexPair(3, 8)));
  std::vector<int> halves = {EdgeBetween(mesh, 3, mid),
                             EdgeBetween(mesh, mid, 8)};
  std::sort(halves.begin(), halves.end());
  EXPECT_EQ(Connectors(mesh), halves);
}

// A 16-facet cylinder's facet lines run between its rims' vertices, each a
// corner of three flat sectors like the gable apex; across each lies the
// next facet line, as sharp: no crease stands out.
TEST(CornerConnectorsTest, ACylindersFacetLinesAreNoConnectors) {
  EXPECT_THAT(Connectors(ToTriMesh(PrismMesh(RegularPolygon(16), 3))),
              IsEmpty());
}

// A flat roof is a box: the top's diagonals are flat; tilted, the sector
// test or the excess rejects any diagonal at a box corner (four creases).
TEST(CornerConnectorsTest, NoConnectorWithoutARidge) {
  EXPECT_THAT(Connectors(ToTriMesh(CubeMesh(1))), IsEmpty());
  EXPECT_THAT(Connectors(ToTriMesh(CubeMesh(3))), IsEmpty());
}

// A 10 x 10 x 5 box whose top edges are all chamfered `inset` wide and
// `drop` deep. By default 2 mm wide at 20 degrees: at each top corner the
// two chamfers meet in a 28-degree line from the turn of the two 20-degree
// chamfer tops (|d| = E = 3.5 degrees, under kCrispMinDeg) down to the
// junction of the 90-degree vertical and the two 70-degree chamfer feet
// (four flat sectors). Vertices: bottom 0-3, the chamfer feet's corners
// 4-7 (above 0-3), the top's 8-11.
MeshArrays ChamferedBox(double inset = 2,
                        double drop = 2 * std::tan(20 * kRadPerDeg)) {
  const double foot = 5 - drop, i = inset, o = 10 - inset;
  MeshArrays m;
  m.positions = {{0, 0, 0},    {10, 0, 0},    {10, 10, 0},    {0, 10, 0},
                 {0, 0, foot}, {10, 0, foot}, {10, 10, foot}, {0, 10, foot},
                 {i, i, 5},    {o, i, 5},     {o, o, 5},      {i, o, 5}};
  auto quad = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  };
  quad(0, 3, 2, 1);  // Bottom.
  for (uint32_t k = 0; k < 4; ++k) {
    const uint32_t j = (k + 1) % 4;
    quad(k, j, j + 4, k + 4);          // Side.
    quad(k + 4, j + 4, j + 8, k + 8);  // Chamfer.
  }
  quad(8, 9, 10, 11);  // Top.
  return m;
}

// The corner lines are found only with junctions: one end is a junction,
// the other a turn of small defect.
TEST(CornerConnectorsTest, AChamferedBoxsCornerLinesNeedJunctionEnds) {
  const TriMesh mesh = ToTriMesh(ChamferedBox());
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  std::vector<int> lines, edges;
  for (uint32_t k = 0; k < 4; ++k) {
    lines.push_back(EdgeBetween(mesh, int(k + 4), int(k + 8)));
  }
  std::sort(lines.begin(), lines.end());
  for (size_t e = 0; e < mesh.n_edges(); ++e) {
    if (m->face_angle[e] >= 15 * kRadPerDeg &&
        !std::binary_search(lines.begin(), lines.end(), int(e))) {
      edges.push_back(int(e));
    }
  }
  ASSERT_EQ(edges.size(), 16u);
  EXPECT_NEAR(m->face_angle[lines[0]] / kRadPerDeg, 27.9, 0.1);
  EXPECT_THAT(CornerConnectorEdges(mesh, m->face_angle, m->face_normal,
                                   m->angle_defect, kFace, edges, nullptr),
              IsEmpty());
  EXPECT_EQ(CornerConnectorEdges(mesh, m->face_angle, m->face_normal,
                                 m->angle_defect, kFace, edges, nullptr, true),
            lines);
  // Without the chamfers' feet kept, the lower end has one kept edge.
  std::vector<int> no_feet;
  for (int e : edges) {
    if (std::fabs(m->face_angle[e] - 70 * kRadPerDeg) > 1e-6) {
      no_feet.push_back(e);
    }
  }
  EXPECT_THAT(
      CornerConnectorEdges(mesh, m->face_angle, m->face_normal, m->angle_defect,
                           kFace, no_feet, nullptr, true),
      IsEmpty());
}

// The same box chamfered steeply, 3 mm down the walls and 15 degrees off
// them: the chamfer feet are four 15-degree lines, one edge each, and at
// each wall corner the kept vertical and chamfer corner line meet two of
// them (four flat sectors). Each foot needs the next as its partner: found
// only with pairs, and all four go when one corner line is not kept.
TEST(CornerConnectorsTest, ASteepChamfersFeetAreFoundAsPairs) {
  const TriMesh mesh =
      ToTriMesh(ChamferedBox(3 * std::tan(15 * kRadPerDeg), 3));
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  std::vector<int> feet, kept;
  for (int k = 0; k < 4; ++k) {
    feet.push_back(EdgeBetween(mesh, k + 4, (k + 1) % 4 + 4));
  }
  std::sort(feet.begin(), feet.end());
  EXPECT_NEAR(m->face_angle[feet[0]] / kRadPerDeg, 15.0, 1e-6);
  for (size_t e = 0; e < mesh.n_edges(); ++e) {
    if (m->face_angle[e] >= kFace.upper_rad) kept.push_back(int(e));
  }
  ASSERT_EQ(kept.size(), 16u);  // Bottom, verticals, corner lines, top.
  auto connectors = [&](const std::vector<int>& edges, bool pairs) {
    return CornerConnectorEdges(mesh, m->face_angle, m->face_normal,
                                m->angle_defect, kFace, edges, nullptr, true,
                                pairs);
  };
  EXPECT_THAT(connectors(kept, false), IsEmpty());
  EXPECT_EQ(connectors(kept, true), feet);
  const int corner_line = EdgeBetween(mesh, 4, 8);
  kept.erase(std::find(kept.begin(), kept.end(), corner_line));
  EXPECT_THAT(connectors(kept, true), IsEmpty());
}

// The detector keeps the ridge, and a junction at each apex; the rule off,
// the ridge is lost.
TEST(CornerConnectorsTest, TheDetectorKeepsTheRidgeOnlyWithTheRule) {
  const MeshArrays roof = RoofBlock(12, 10);
  auto has_ridge = [](const DetectionResult& r) {
    return std::any_of(r.edges.begin(), r.edges.end(),
                       [](const auto& e) { return e.v0 == 3 && e.v1 == 8; });
  };
  const auto on = DetectFeatures(roof, DetectOptions{});
  ASSERT_TRUE(on.ok());
  EXPECT_TRUE(has_ridge(*on));
  EXPECT_EQ(on->edges.size(), 15u);
  DetectOptions off;
  off.rules.corner_connectors = false;
  const auto without = DetectFeatures(roof, off);
  ASSERT_TRUE(without.ok());
  EXPECT_FALSE(has_ridge(*without));
}

}  // namespace
}  // namespace ridgeline
