// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/line_corners.h"

#include <cmath>

#include "core/angles.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

int VertexAt(const TriMesh& mesh, double x, double y, double z) {
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    if (std::fabs(p[0] - x) + std::fabs(p[1] - y) + std::fabs(p[2] - z) <
        1e-9) {
      return v.idx();
    }
  }
  return -1;
}

// The 18-degree chamfered box (n = 8): its top is [-0.75, 0.75]^2 at
// z = 1, and the chamfer ring's inner line runs round the top's rim. At
// the top's corner three creases meet (the two sides and the mitre); in
// the middle of a side only the side's own two edges are strong.
TEST(LineCornersTest, ACornerIsWhereTwoMoreCreasesMeetTheLine) {
  const TriMesh mesh = ToTriMesh(ChamferedBox(18, 8).mesh);
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const LineCorners corners(mesh, m.face_angle, true);
  const LineCorners off(mesh, m.face_angle, false);
  // The side x = 0.75 is cut into 8 edges of 0.1875: its last two before
  // the corner (0.75, 0.75).
  const int corner = VertexAt(mesh, 0.75, 0.75, 1);
  const int before = VertexAt(mesh, 0.75, 0.5625, 1);
  const int middle = VertexAt(mesh, 0.75, 0.375, 1);
  ASSERT_GE(corner, 0);
  ASSERT_GE(before, 0);
  ASSERT_GE(middle, 0);
  const int last = EdgeBetween(mesh, before, corner);
  const int second = EdgeBetween(mesh, middle, before);
  ASSERT_GE(last, 0);
  ASSERT_GE(second, 0);
  ASSERT_NEAR(m.face_angle[last], 18 * kRadPerDeg, 1e-9);
  ASSERT_NEAR(m.face_angle[second], 18 * kRadPerDeg, 1e-9);
  // Arriving at the corner with nothing ahead, or going on into a flat
  // edge, two creases besides the line remain: a corner. Going on along
  // one of them leaves one: not three creases besides the two walked.
  EXPECT_TRUE(corners.StopsAt(corner, last, -1));
  int flat = 0, strong = 0;
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(corner))) {
    const int g = mesh.edge_handle(h).idx();
    if (g == last) continue;
    const bool crease = m.face_angle[g] >= kLineCornerMinDeg * kRadPerDeg;
    ++(crease ? strong : flat);
    EXPECT_EQ(corners.StopsAt(corner, last, g), !crease) << g;
    EXPECT_FALSE(off.StopsAt(corner, last, g)) << g;
  }
  EXPECT_EQ(strong, 2);  // The next side's first edge and the mitre.
  EXPECT_GT(flat, 0);
  // Along the line, the two line edges are the only strong ones there.
  EXPECT_FALSE(corners.StopsAt(before, second, last));
  EXPECT_FALSE(corners.StopsAt(before, last, second));
  EXPECT_FALSE(corners.StopsAt(before, second, -1));
}

// Boundary edges count as strong (face angle pi), but two lines that cross
// or meet as a T are no corner: a crease reaching the straight rim of an
// open sheet meets one line going on straight, and on a coarse cone the
// facet lines and rings cross at every vertex.
TEST(LineCornersTest, LinesThatGoOnStraightThroughAVertexAreNoCorner) {
  constexpr int kN = 8;
  // A 10-degree fold: the rim turns by 10 degrees over the crease.
  const double slope = std::tan(5 * kRadPerDeg);
  const TriMesh mesh = ToTriMesh(HeightFieldMesh(
      [=](double x, double) { return slope * std::fabs(x); }, kN));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const LineCorners corners(mesh, m.face_angle, true);
  // The crease is the column i = kN / 2; its first edge starts on the rim.
  const int i = kN / 2;
  const int rim = i, inside = (kN + 1) + i;
  const int first = EdgeBetween(mesh, rim, inside);
  ASSERT_GE(first, 0);
  ASSERT_TRUE(mesh.is_boundary(TriMesh::VertexHandle(rim)));
  EXPECT_FALSE(corners.StopsAt(rim, first, -1));
  // The sheet's corner vertex 0: its two rim edges meet at 90 degrees and
  // end there, and a walk arriving along the diagonal stops.
  const int diagonal = EdgeBetween(mesh, 0, (kN + 1) + 1);
  ASSERT_GE(diagonal, 0);
  EXPECT_TRUE(corners.StopsAt(0, diagonal, -1));
}

// The box's corner (0.75, 0.75, 1) on clean ground bends nothing between
// kAmplitudeFlatDeg and kLineCornerMinDeg either way: not on noise. Under
// 2% noise its two-ring bends both ways by like amounts. Without signed
// angles the test is off and every corner counts as on noise.
TEST(LineCornersTest, ACornerIsOnNoiseWhereSmallBendsGoBothWays) {
  const Fixture clean = ChamferedBox(18, 8);
  const TriMesh mesh = ToTriMesh(clean.mesh);
  const int corner = VertexAt(mesh, 0.75, 0.75, 1);
  ASSERT_GE(corner, 0);
  const auto signed_angles = [](const TriMesh& t, const MeshMeasures& m) {
    std::vector<double> a(t.n_edges());
    for (size_t e = 0; e < a.size(); ++e) {
      a[e] = EdgeConvexity(t, m, static_cast<int>(e)) * m.face_angle[e];
    }
    return a;
  };
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  EXPECT_FALSE(LineCorners(mesh, m.face_angle, true, signed_angles(mesh, m))
                   .OnNoise(corner));
  EXPECT_TRUE(LineCorners(mesh, m.face_angle, true).OnNoise(corner));
  int on_noise = 0;
  for (const uint64_t seed : {1, 2, 3, 4}) {
    const TriMesh noisy = ToTriMesh(WithNormalNoise(clean, 0.02, seed).mesh);
    const MeshMeasures n = ComputeMeasures(noisy, {}).value();
    const LineCorners corners(noisy, n.face_angle, true,
                              signed_angles(noisy, n));
    on_noise += corners.OnNoise(corner);
  }
  EXPECT_EQ(on_noise, 4);
}

}  // namespace
}  // namespace ridgeline
