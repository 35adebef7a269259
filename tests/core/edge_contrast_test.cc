// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/edge_contrast.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/angles.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/cad_export_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

struct Classified {
  TriMesh mesh;
  MeshMeasures measures;
  EdgeContrast contrast;
};

Classified Classify(const MeshArrays& arrays) {
  Classified c;
  c.mesh = ToTriMesh(arrays);
  c.measures = ComputeMeasures(c.mesh, {}).value();
  c.contrast =
      ClassifyEdgeContrast(c.mesh, c.measures, c.measures.face_angle, kFace)
          .value();
  return c;
}

MeshArrays Subdivided(const MeshArrays& arrays) {
  return MidpointSubdivide(arrays).mesh;
}

std::set<int> SmoothSet(const Classified& c) {
  return {c.contrast.smooth_turning.begin(), c.contrast.smooth_turning.end()};
}

// Vertical (side) edges of a prism: both ends at the same x, y.
bool IsVertical(const TriMesh& mesh, OpenMesh::SmartEdgeHandle e) {
  const auto p = mesh.point(e.v0()), q = mesh.point(e.v1());
  return std::fabs(p[0] - q[0]) < 1e-12 && std::fabs(p[1] - q[1]) < 1e-12;
}

TEST(EdgeContrastTest, CoarseCylinderFacetEdgesAreSmoothTurningRimsAreNot) {
  for (int k : {6, 8, 12}) {
    const Classified c = Classify(PrismMesh(RegularPolygon(k), 2.0));
    const std::set<int> smooth(c.contrast.smooth_turning.begin(),
                               c.contrast.smooth_turning.end());
    for (auto e : c.mesh.edges()) {
      EXPECT_EQ(smooth.count(e.idx()) == 1, IsVertical(c.mesh, e))
          << "k " << k << " edge " << e.idx();
    }
    EXPECT_EQ(smooth.size(), static_cast<size_t>(k));
  }
}

TEST(EdgeContrastTest, SubdividedCylinderFacetLinesStaySmoothTurning) {
  // Split 1-to-4, each facet line is two halves with a flat band of split
  // triangles between it and the next line: judged across the band, by
  // geometry, the lines still turn steadily.
  for (int k : {6, 8, 12, 16}) {
    const Classified c =
        Classify(Subdivided(PrismMesh(RegularPolygon(k), 2.0)));
    const std::set<int> smooth = SmoothSet(c);
    for (auto e : c.mesh.edges()) {
      const bool facet_line =
          IsVertical(c.mesh, e) &&
          std::hypot(c.mesh.point(e.v0())[0], c.mesh.point(e.v0())[1]) > 0.999;
      EXPECT_EQ(smooth.count(e.idx()) == 1, facet_line)
          << "k " << k << " edge " << e.idx();
    }
    EXPECT_EQ(smooth.size(), static_cast<size_t>(2 * k)) << "k " << k;
  }
}

// A coarse 16-facet cylinder whose top rim is turned by `twist_deg`: each
// side quad is slightly twisted, so its diagonal bends a little (as on
// casting.off's hole walls: 21-24 degree facet lines, 1.7 degree diagonals).
MeshArrays TwistedPrism(int k, double twist_deg) {
  MeshArrays m = PrismMesh(RegularPolygon(k), 0.5);
  const double t = twist_deg * kRadPerDeg;
  for (int i = k; i < 2 * k; ++i) {
    auto& p = m.positions[i];
    p = {std::cos(t) * p[0] - std::sin(t) * p[1],
         std::sin(t) * p[0] + std::cos(t) * p[1], p[2]};
  }
  return m;
}

TEST(EdgeContrastTest, SubdividedTwistedCylinderFacetLinesAreNotCrisp) {
  // Split 1-to-4, the twisted diagonal's midpoint lies halfway to the next
  // facet line, and its halves are the first edges the walk across the band
  // meets. They cannot speak for the side (far weaker than the facet line),
  // so the walk goes on to the next facet line, which the unsplit mesh's
  // one-face search sees at once: the facet lines stay smooth-turning,
  // never crisp. (Twisted by 6 degrees, the diagonal bends more than a
  // quarter of the facet line and is nearly parallel to it: a rival, where
  // the walk stops; split, the lines are then no longer smooth-turning,
  // though still not crisp.)
  for (double twist_deg : {1.0, 3.0}) {
    SCOPED_TRACE(twist_deg);
    const MeshArrays coarse = TwistedPrism(16, twist_deg);
    const Classified c = Classify(coarse);
    EXPECT_THAT(c.contrast.crisp, ::testing::IsEmpty());
    EXPECT_EQ(c.contrast.smooth_turning.size(), 16u);
    const Classified f = Classify(Subdivided(coarse));
    EXPECT_THAT(f.contrast.crisp, ::testing::IsEmpty());
    EXPECT_EQ(f.contrast.smooth_turning.size(), 32u);
  }
}

TEST(EdgeContrastTest, ShortHexagonalPrismIsAPartNotACylinder) {
  // A hexagonal nut: its corners are shorter than its faces are wide; a
  // facet strip of a coarse cylinder is longer than it is wide.
  for (const MeshArrays& nut :
       {PrismMesh(RegularPolygon(6), 0.4),
        Subdivided(PrismMesh(RegularPolygon(6), 0.4))}) {
    EXPECT_TRUE(Classify(nut).contrast.smooth_turning.empty());
  }
}

TEST(EdgeContrastTest, OneChamferedCornerIsARunOfTwoAndKept) {
  // The unit square with its (1, 1) corner cut at 45 degrees: the cut's
  // two vertical edges turn 45 degrees each, the same way, one face apart.
  const Classified c =
      Classify(PrismMesh({{0, 0}, {1, 0}, {1, 0.7}, {0.7, 1}, {0, 1}}, 1.0));
  EXPECT_TRUE(c.contrast.smooth_turning.empty());
}

TEST(EdgeContrastTest, ChamfersBothSidesOfAWideFaceAreKept) {
  // A plate 3 wide with 45-degree chamfers along both top edges: each
  // chamfer line has a chamfer line of the same angle across the whole top
  // face, which is no narrow facet band of a cylinder.
  const Classified c = Classify(PrismMesh(
      {{0, 0}, {3, 0}, {3, 0.2}, {2.95, 0.25}, {0.05, 0.25}, {0, 0.2}}, 1.0));
  EXPECT_TRUE(c.contrast.smooth_turning.empty());
}

TEST(EdgeContrastTest, ChamfersBothSidesOfAWideFaceAreKeptSubdivided) {
  const Classified c = Classify(Subdivided(PrismMesh(
      {{0, 0}, {3, 0}, {3, 0.2}, {2.95, 0.25}, {0.05, 0.25}, {0, 0.2}}, 1.0)));
  EXPECT_TRUE(c.contrast.smooth_turning.empty());
}

TEST(EdgeContrastTest, ChamferTopChamferOfANarrowRingIsKept) {
  // A ring's outer chamfer, narrow top and inner chamfer: four parallel
  // 45-degree lines over bands of about one width, as a coarse 8-sided
  // cylinder would have, but only two middles side by side.
  const MeshArrays ring = PrismMesh(
      {{0, 0}, {0.3, 0}, {0.3, 0.9}, {0.2, 1}, {0.1, 1}, {0, 0.9}}, 1.0);
  EXPECT_TRUE(Classify(ring).contrast.smooth_turning.empty());
  EXPECT_TRUE(Classify(Subdivided(ring)).contrast.smooth_turning.empty());
}

TEST(EdgeContrastTest, BoxEdgesAreNeitherSmoothNorCrisp) {
  const Classified c = Classify(CubeMesh(1));
  EXPECT_TRUE(c.contrast.crisp.empty());
  EXPECT_TRUE(c.contrast.smooth_turning.empty());
}

TEST(EdgeContrastTest, ShallowCreaseBetweenFlatsIsCrisp) {
  // z = 0.09 |x|: a 10.3-degree crease along x = 0, flat on both sides.
  const int n = 8;
  const Classified c = Classify(
      HeightFieldMesh([](double x, double) { return 0.09 * std::fabs(x); }, n));
  ASSERT_EQ(c.contrast.crisp.size(), static_cast<size_t>(n));
  for (int e : c.contrast.crisp) {
    const auto eh = OpenMesh::make_smart(TriMesh::EdgeHandle(e), c.mesh);
    EXPECT_EQ(c.mesh.point(eh.v0())[0], 0);
    EXPECT_EQ(c.mesh.point(eh.v1())[0], 0);
    EXPECT_NEAR(c.measures.face_angle[e], 2 * std::atan(0.09), 1e-9);
  }
}

TEST(EdgeContrastTest, SubdividedShallowCreaseStaysCrisp) {
  const int n = 8;
  const Classified c = Classify(Subdivided(HeightFieldMesh(
      [](double x, double) { return 0.09 * std::fabs(x); }, n)));
  EXPECT_EQ(c.contrast.crisp.size(), static_cast<size_t>(2 * n));
  for (int e : c.contrast.crisp) {
    const auto eh = OpenMesh::make_smart(TriMesh::EdgeHandle(e), c.mesh);
    EXPECT_EQ(c.mesh.point(eh.v0())[0], 0);
    EXPECT_EQ(c.mesh.point(eh.v1())[0], 0);
  }
}

// A plate 3 wide with 10-degree chamfers 0.25 wide along both top edges,
// `length` long, each chamfer line one edge.
MeshArrays ChamferedPlate(double length) {
  const double drop = 0.25 * std::tan(10 * kRadPerDeg);
  return PrismMesh({{0, 0},
                    {3, 0},
                    {3, 0.3 - drop},
                    {2.75, 0.3},
                    {0.25, 0.3},
                    {0, 0.3 - drop}},
                   length);
}

TEST(EdgeContrastTest, ShallowChamfersAcrossAWideFaceAreCrisp) {
  // The plate 6 long, split 1-to-4: each chamfer line is two halves of a
  // strip more than twice as long as its bands are wide, so it goes on as
  // a line inside itself. Each chamfer's top line has a like line across
  // the whole top face, ten times as far as its own chamfer's other line:
  // no noise beside it.
  const Classified c = Classify(Subdivided(ChamferedPlate(6.0)));
  ASSERT_EQ(c.contrast.crisp.size(), 4u);
  for (int e : c.contrast.crisp) {
    EXPECT_NEAR(c.measures.face_angle[e], 10 * kRadPerDeg, 1e-9);
  }
}

TEST(EdgeContrastTest, ShortCrispLineIsNoLineWholeOrSplit) {
  // The plate 1 long: a chamfer line shorter than twice the band across the
  // top face, ending where the plate does. Whole, it is one edge that goes
  // on nowhere; split 1-to-4, each half goes straight on into the other,
  // which says nothing about the crease: neither is crisp.
  EXPECT_TRUE(Classify(ChamferedPlate(1.0)).contrast.crisp.empty());
  EXPECT_TRUE(Classify(Subdivided(ChamferedPlate(1.0))).contrast.crisp.empty());
}

// A plate 4 wide with an 11.4-degree ridge along its top, `length` long:
// two top faces 2 wide, each bounded by an 84-degree edge to a side wall;
// the ridge is one edge whose ends turn 90 degrees into the end caps.
MeshArrays RidgedPlate(double length) {
  return PrismMesh({{0, 0}, {4, 0}, {4, 1}, {2, 1.2}, {0, 1}}, length);
}

// The crisp edges of `c` along the ridge of RidgedPlate (x = 2, y = 1.2).
int CrispOnRidge(const Classified& c) {
  int n = 0;
  for (int e : c.contrast.crisp) {
    const auto eh = OpenMesh::make_smart(TriMesh::EdgeHandle(e), c.mesh);
    for (auto v : {eh.v0(), eh.v1()}) {
      EXPECT_NEAR(c.mesh.point(v)[0], 2, 1e-12);
      EXPECT_NEAR(c.mesh.point(v)[1], 1.2, 1e-12);
    }
    ++n;
  }
  return n;
}

TEST(EdgeContrastTest, ShortRidgeFramedByBroadFacesIsCrispWholeOrSplit) {
  // The plate 1 long: the ridge is shorter than twice its faces are wide
  // and goes on nowhere, but each face is flat out to a sharp edge 2 away,
  // twice as far as the ridge is long: a crease where two broad faces meet.
  EXPECT_EQ(CrispOnRidge(Classify(RidgedPlate(1.0))), 1);
  EXPECT_EQ(CrispOnRidge(Classify(Subdivided(RidgedPlate(1.0)))), 2);
  // Without the rule it is no line.
  Classified off = Classify(RidgedPlate(1.0));
  off.contrast = ClassifyEdgeContrast(
                     off.mesh, off.measures, off.measures.face_angle, kFace,
                     nullptr, nullptr, nullptr, ContrastRules{false, false})
                     .value();
  EXPECT_EQ(CrispOnRidge(off), 0);
}

TEST(EdgeContrastTest, RidgeLongerThanItsFacesAreBroadIsNoFrame) {
  // The plate 3 long: faces 2 wide are less than kFramedAspect times the
  // ridge's length (a thread flank's facet edge between its crests is so),
  // nor is the ridge a strip twice as long as they are wide.
  EXPECT_EQ(CrispOnRidge(Classify(RidgedPlate(3.0))), 0);
  EXPECT_EQ(CrispOnRidge(Classify(Subdivided(RidgedPlate(3.0)))), 0);
}

TEST(EdgeContrastTest, ShallowFoldsSideBySideAreNotCrisp) {
  // z = 0.09 |x| + 0.09 |x - 0.25|: two 10-degree creases one grid step
  // apart; each has the other across it, as noise would.
  const Classified c = Classify(HeightFieldMesh(
      [](double x, double) {
        return 0.09 * std::fabs(x) + 0.09 * std::fabs(x - 0.25);
      },
      8));
  EXPECT_TRUE(c.contrast.crisp.empty());
  // Split 1-to-4, a flat band lies between them.
  const Classified split = Classify(Subdivided(HeightFieldMesh(
      [](double x, double) {
        return 0.09 * std::fabs(x) + 0.09 * std::fabs(x - 0.25);
      },
      8)));
  EXPECT_TRUE(split.contrast.crisp.empty());
}

// The crisp edges of `c` whose two ends both lie at height z.
int CrispAtHeight(const Classified& c, double z) {
  int n = 0;
  for (int e : c.contrast.crisp) {
    const auto eh = OpenMesh::make_smart(TriMesh::EdgeHandle(e), c.mesh);
    n += std::fabs(c.mesh.point(eh.v0())[2] - z) < 1e-9 &&
         std::fabs(c.mesh.point(eh.v1())[2] - z) < 1e-9;
  }
  return n;
}

TEST(EdgeContrastTest, OneEdgeChamferLinesRoundABoxAreCrisp) {
  // A 4 x 2.4 x 1 box chamfered 0.2 wide all round its top, each side of
  // the chamfer one edge; no vertex but the chamfer's and the box's
  // corners, so every vertex is on a feature. A 30-degree chamfer's top
  // line is 30 degrees, a 60-degree one's lower line is: four edges, which
  // turn by a right angle into each other at the box's corners.
  for (double chamfer_deg : {30.0, 60.0}) {
    const Classified c = Classify(ExportChamferedBlock(chamfer_deg, 0, 1).mesh);
    ASSERT_EQ(c.contrast.crisp.size(), 4u) << chamfer_deg;
    for (int e : c.contrast.crisp) {
      EXPECT_NEAR(c.measures.face_angle[e], 30 * kRadPerDeg, 1e-9);
    }
    const double drop = 0.2 * std::tan(chamfer_deg * kRadPerDeg);
    EXPECT_EQ(CrispAtHeight(c, chamfer_deg == 30 ? 1 : 1 - drop), 4);
  }
}

TEST(EdgeContrastTest, ShallowRimOfASixteenGonIsCrisp) {
  // A boss cut into 16 segments under a 30-degree chamfer: the chamfer's
  // top line turns by 22.5 degrees at every vertex, more than a straight
  // continuation allows, into its next edge, which stands out as well.
  const Classified c = Classify(ExportBossPlate(16, 3, 30).mesh);
  EXPECT_EQ(CrispAtHeight(c, 1.6), 16);
}

// The bottom of a groove meshed one triangle wide, as gmsh cuts a narrow
// cylinder band: a 168-degree arc of radius 8, 2 wide (x in [0, 2]), its
// circles at x = 0 and 2 at every 24 degrees, each cell between them split
// into four triangles at a vertex on the cylinder at x = 1 in its middle, so
// that every band edge but the cells' sides runs diagonally from one wall's
// crease to the other, straight on through that vertex; each wall a flat
// ring out to radius 9, meeting the band at 90 degrees.
MeshArrays ZigZagGrooveBottom() {
  MeshArrays m;
  const int n = 8;
  const double step = 24 * kRadPerDeg;
  auto add = [&m](double x, double r, double phi) {
    m.positions.push_back({x, r * std::cos(phi), r * std::sin(phi)});
    return static_cast<uint32_t>(m.positions.size() - 1);
  };
  std::vector<std::array<uint32_t, 4>> ring;  // Band x=0, x=2; walls.
  for (int k = 0; k < n; ++k) {
    ring.push_back({add(0, 8, k * step), add(2, 8, k * step),
                    add(0, 9, k * step), add(2, 9, k * step)});
  }
  for (int k = 0; k + 1 < n; ++k) {
    const auto& p = ring[k];
    const auto& q = ring[k + 1];
    const uint32_t mid = add(1, 8, (k + 0.5) * step);
    m.triangles.push_back({p[0], q[0], mid});  // Band, round `mid`.
    m.triangles.push_back({q[0], q[1], mid});
    m.triangles.push_back({q[1], p[1], mid});
    m.triangles.push_back({p[1], p[0], mid});
    m.triangles.push_back({p[0], p[2], q[2]});  // Wall at x = 0.
    m.triangles.push_back({p[0], q[2], q[0]});
    m.triangles.push_back({p[1], q[1], q[3]});  // Wall at x = 2.
    m.triangles.push_back({p[1], q[3], p[3]});
  }
  return m;
}

TEST(EdgeContrastTest, DiagonalsOfAGrooveOneTriangleWideAreNotCrisp) {
  const MeshArrays arrays = ZigZagGrooveBottom();
  Classified c;
  c.mesh = ToTriMesh(arrays);
  c.measures = ComputeMeasures(c.mesh, {}).value();
  int diagonals = 0;
  for (auto e : c.mesh.edges()) {
    const double dx = c.mesh.point(e.v0())[0] - c.mesh.point(e.v1())[0];
    if (std::fabs(std::fabs(dx) - 1) < 1e-12) {
      ++diagonals;
      EXPECT_GT(c.measures.face_angle[e.idx()], kCrispMinDeg * kRadPerDeg);
    }
  }
  ASSERT_GT(diagonals, 0);
  // The creases the diagonals run between are theta_u-strong edges of their
  // own faces: excused as a one-facet chamfer's other line, they let
  // diagonals be crisp, as the rule off shows.
  for (bool apart : {false, true}) {
    ContrastRules rules;
    rules.apart_strong_neighbours = apart;
    const EdgeContrast contrast =
        ClassifyEdgeContrast(c.mesh, c.measures, c.measures.face_angle, kFace,
                             nullptr, nullptr, nullptr, rules)
            .value();
    if (apart) {
      EXPECT_TRUE(contrast.crisp.empty());
    } else {
      EXPECT_FALSE(contrast.crisp.empty());
    }
  }
}

TEST(EdgeContrastTest, DiagonalsOfAGrooveSplitOneToFourAreNotCrispEither) {
  // Split, half of each diagonal touches no wall crease; its straight line
  // through the midpoint does, as the whole diagonal did.
  Classified c;
  c.mesh = ToTriMesh(Subdivided(ZigZagGrooveBottom()));
  c.measures = ComputeMeasures(c.mesh, {}).value();
  ContrastRules rules;
  rules.apart_strong_neighbours = true;
  EXPECT_TRUE(ClassifyEdgeContrast(c.mesh, c.measures, c.measures.face_angle,
                                   kFace, nullptr, nullptr, nullptr, rules)
                  ->crisp.empty());
}

TEST(EdgeContrastTest, StopsWhenAsked) {
  const Classified c = Classify(CubeMesh(2));
  StopToken stop;
  stop.RequestStop();
  EXPECT_EQ(ClassifyEdgeContrast(c.mesh, c.measures, c.measures.face_angle,
                                 kFace, &stop)
                .status()
                .code(),
            absl::StatusCode::kCancelled);
}

}  // namespace
}  // namespace ridgeline
