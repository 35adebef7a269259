// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/corner_connectors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "core/angles.h"
#include "core/detect.h"
#include "core/measures.h"
#include "core/mesh_file_reader.h"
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

// An upright plate, 6 thick, whose top is cut off at both ends: from each
// side the outline bends 60 degrees into a 13.9 mm chamfer, then 30 into
// the 36 mm top (tests/data/cad_holdout6, slotted_angle). Profile vertices
// 0-5, their copies across the plate 6-11: the 30-degree bends are the
// edges 3-9 and 4-10, one mesh edge each, between corners of three flat
// sectors (|d| = E = 30). Across the top each sees the other, as sharp,
// 36 away against the chamfer's 13.9 on its other side (within
// kBandWidthRatio): no contrast, unless a rival across a plane (36 against
// the line's 6, beside the chamfer's 60-degree line) counts for nothing.
TEST(CornerConnectorsTest, APlatesLikeBendsAcrossItsTopNeedFarRims) {
  const double h = 50 - 12 * std::tan(30 * kRadPerDeg);
  const TriMesh mesh = ToTriMesh(
      PrismMesh({{0, 0}, {60, 0}, {60, h}, {48, 50}, {12, 50}, {0, h}}, 6));
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  std::vector<int> bends = {EdgeBetween(mesh, 3, 9), EdgeBetween(mesh, 4, 10)};
  std::sort(bends.begin(), bends.end());
  EXPECT_NEAR(m->face_angle[bends[0]] / kRadPerDeg, 30.0, 1e-6);
  std::vector<int> kept;
  for (size_t e = 0; e < mesh.n_edges(); ++e) {
    if (m->face_angle[e] >= kFace.upper_rad) kept.push_back(int(e));
  }
  ASSERT_EQ(kept.size(), 16u);  // Two outlines of six, four cross lines.
  auto connectors = [&](bool far_rims) {
    return CornerConnectorEdges(mesh, m->face_angle, m->face_normal,
                                m->angle_defect, kFace, kept, nullptr, true,
                                true, far_rims);
  };
  EXPECT_THAT(connectors(false), IsEmpty());
  EXPECT_EQ(connectors(true), bends);
}

// A thinner plate (2) rounded off coarsely instead: each side bends into
// the top by three 30-degree bends 8 mm apart, as a 90-degree round cut
// into three facets would. Every band is wider than three line lengths;
// what tells is the other side. The top and middle bends have one more
// 30-degree bend there, no sharp crease: a facet run, whose like lines
// stay rivals with far rims. The lowest bends (2-10 and 7-15) have the
// wall there, ending in the sharp bottom edge, as the chamfer's bend has
// its 60-degree line: far rims excuse their rival as crisp's contrast does.
// In the detector smooth-turning has read such a run (it is flat there
// before any connector is sought).
TEST(CornerConnectorsTest, FarRimsKeepNoBendBesideAFacetLine) {
  const double c = 8 * std::cos(30 * kRadPerDeg), s = 4, h = 50 - c - s;
  const MeshArrays round = PrismMesh({{0, 0},
                                      {60, 0},
                                      {60, h},
                                      {60 - s, h + c},
                                      {60 - s - c, 50},
                                      {s + c, 50},
                                      {s, h + c},
                                      {0, h}},
                                     2);
  const TriMesh mesh = ToTriMesh(round);
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  std::vector<int> kept;
  for (size_t e = 0; e < mesh.n_edges(); ++e) {
    if (m->face_angle[e] >= kFace.upper_rad) kept.push_back(int(e));
  }
  ASSERT_EQ(kept.size(), 18u);  // Two outlines of eight, two cross lines.
  EXPECT_NEAR(m->face_angle[EdgeBetween(mesh, 4, 12)] / kRadPerDeg, 30.0, 1e-6);
  std::vector<int> lowest = {EdgeBetween(mesh, 2, 10),
                             EdgeBetween(mesh, 7, 15)};
  std::sort(lowest.begin(), lowest.end());
  EXPECT_EQ(
      CornerConnectorEdges(mesh, m->face_angle, m->face_normal, m->angle_defect,
                           kFace, kept, nullptr, true, true, true),
      lowest);
  DetectOptions off;
  off.rules.far_connectors = false;
  const auto with = DetectFeatures(round, DetectOptions{});
  const auto without = DetectFeatures(round, off);
  ASSERT_TRUE(with.ok() && without.ok());
  EXPECT_EQ(with->edges.size(), without->edges.size());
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

// tests/data/cad_holdout7's loose saddle block: its bottom edges are
// chamfered 1.5 mm at 30/60 degrees, and at the corner v39 the bottom and
// two chamfers meet as three planes. The chamfers' 41-degree mitre (18, 39)
// is kept and v39 is its open end; the chamfers' feet, 30-degree lines one
// mesh edge each, run from v39 to the rank-2 corners v40 and v156. Each
// foot needs the other as its partner at v39 (three flat sectors, |d| their
// excess), so the two are kept together with the rule, neither without it.
TEST(CornerConnectorsTest, ChamferFeetEndAtTheMitresOpenEndOnlyWithTheRule) {
  const auto mesh = ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) +
                                 "/cad_holdout7/saddle_block_loose.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  // Vertex ids by first appearance in the STL (its truth file's rule).
  const std::set<std::pair<uint32_t, uint32_t>> feet = {{39, 40}, {39, 156}};
  auto kept = [&](const DetectOptions& options) {
    const auto result = DetectFeatures(*mesh, options);
    EXPECT_TRUE(result.ok()) << result.status();
    int n = 0;
    if (!result.ok()) return n;
    for (const auto& e : result->edges) n += feet.count({e.v0, e.v1});
    return n;
  };
  EXPECT_EQ(kept(DetectOptions{}), 2);
  DetectOptions off;
  off.rules.open_connectors = false;
  EXPECT_EQ(kept(off), 0);
}

// A plate whose bottom face meets a coarse round at a 26-degree line (the
// spanner's handle side meeting its end ring): profile (0, 0), (30, 0),
// then 13 chords 1.2 long turning 9 degrees each, straight back to x = 0
// (46 degrees) and down (90). The 26-degree line joins two cap corners of
// three flat sectors; across it on the round's side lies the first facet
// line, 9 degrees 1.2 away, over A / r, and beyond that a like line as far
// again: a round that would make of the 26-degree line a tangent line of
// 9 x 1.2 / 2.4 = 4.5 degrees. With round_rivals that rival counts for
// nothing; the facet lines themselves keep their rivals (9 against 4.5).
TEST(CornerConnectorsTest, ALineEndingACoarseRoundNeedsRoundRivals) {
  std::vector<std::array<double, 2>> profile = {{0, 0}, {30, 0}};
  for (int k = 0; k < 13; ++k) {
    const double t = (26 + 9 * k) * kRadPerDeg;
    const auto& p = profile.back();
    profile.push_back({p[0] + 1.2 * std::cos(t), p[1] + 1.2 * std::sin(t)});
  }
  profile.push_back({0, profile.back()[1]});
  const int n = static_cast<int>(profile.size());
  const TriMesh mesh = ToTriMesh(PrismMesh(profile, 4));
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  const int line = EdgeBetween(mesh, 1, 1 + n);
  EXPECT_NEAR(m->face_angle[line] / kRadPerDeg, 26.0, 1e-6);
  EXPECT_NEAR(m->face_angle[EdgeBetween(mesh, 2, 2 + n)] / kRadPerDeg, 9.0,
              1e-6);
  std::vector<int> kept;
  for (size_t e = 0; e < mesh.n_edges(); ++e) {
    if (m->face_angle[e] >= kFace.upper_rad) kept.push_back(int(e));
  }
  auto connectors = [&](bool round_rivals) {
    return CornerConnectorEdges(mesh, m->face_angle, m->face_normal,
                                m->angle_defect, kFace, kept, nullptr, true,
                                true, true, true, true, round_rivals);
  };
  EXPECT_THAT(connectors(false), IsEmpty());
  EXPECT_THAT(connectors(true), ElementsAre(line));
}

// tests/data/cad_holdout14's spanner (angle20): where the handle meets the
// end ring, a vertical 26-degree line and two chamfer mitres (14 degrees
// at the top, 19 at the bottom) run from the bottom outline to the top one
// on each side. The mitres' outline ends are corners of three planar
// sectors whose defect, their excess, is under the 8-degree floor (3.7 and
// 7.7 degrees); the vertical line's rival is the ring's next facet line.
// All six edges are kept with both rules, none without either.
TEST(CornerConnectorsTest, TheSpannersJunctionLinesNeedPlanarEndsAndRounds) {
  const auto mesh = ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) +
                                 "/cad_holdout14/spanner_angle20.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  // Vertex ids by first appearance in the STL (its truth file's rule).
  const std::set<std::pair<uint32_t, uint32_t>> chain = {
      {2, 3}, {3, 35}, {35, 195}, {90, 210}, {210, 379}, {353, 379}};
  auto kept = [&](const DetectOptions& options) {
    const auto result = DetectFeatures(*mesh, options);
    EXPECT_TRUE(result.ok()) << result.status();
    int k = 0;
    if (!result.ok()) return k;
    for (const auto& e : result->edges) k += chain.count({e.v0, e.v1});
    return k;
  };
  EXPECT_EQ(kept(DetectOptions{}), 6);
  DetectOptions no_planar;
  no_planar.rules.planar_connector_ends = false;
  EXPECT_EQ(kept(no_planar), 0);
  DetectOptions no_rounds;
  no_rounds.rules.round_rivals = false;
  EXPECT_EQ(kept(no_rounds), 0);
}

}  // namespace
}  // namespace ridgeline
