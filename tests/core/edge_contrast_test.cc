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
