// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/trihedral_corners.h"

#include <cmath>

#include "core/angles.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const double kUpper = 40 * kRadPerDeg;  // theta_u of the face angle.
const double kLower = 20 * kRadPerDeg;  // theta_l of the angle defect.

// A box corner at the origin as a fan: vertex 0 with the ring x, xy, y,
// yz, z, zx, so three 90-degree creases (to x, y, z) and a flat edge in
// the middle of each sector. `lift` raises the xy ring point off its plane:
// that sector bends.
TriMesh CornerFan(double lift = 0.0) {
  MeshArrays m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, lift}, {0, 1, 0},
                 {0, 1, 1}, {0, 0, 1}, {1, 0, 1}};
  for (uint32_t k = 1; k <= 6; ++k) m.triangles.push_back({0, k, k % 6 + 1});
  return ToTriMesh(m);
}

MeshMeasures Measures(const TriMesh& mesh) {
  auto m = ComputeMeasures(mesh, std::vector<bool>(mesh.n_edges(), false));
  EXPECT_TRUE(m.ok());
  return *m;
}

TEST(TrihedralCornersTest, SphericalExcessOfKnownTriangles) {
  // The octant: three right sides enclose an eighth of the sphere.
  EXPECT_NEAR(SphericalExcess(M_PI / 2, M_PI / 2, M_PI / 2), M_PI / 2, 1e-12);
  // Two right sides: a lune's half, as wide as the third side.
  EXPECT_NEAR(SphericalExcess(M_PI / 2, M_PI / 2, 1.0), 1.0, 1e-12);
  // No triangle: one side as long as the other two together.
  EXPECT_LT(SphericalExcess(1.0, 0.4, 0.6), 0);
  EXPECT_LT(SphericalExcess(M_PI, 0.5, 0.5), 0);
}

TEST(TrihedralCornersTest, ABoxCornerIsOne) {
  const TriMesh mesh = CornerFan();
  const MeshMeasures m = Measures(mesh);
  EXPECT_NEAR(m.angle_defect[0], M_PI / 2, 1e-9);
  EXPECT_TRUE(IsTrihedralCorner(mesh, m.face_angle, m.face_angle, kUpper,
                                m.angle_defect, kLower, 0));
}

TEST(TrihedralCornersTest, DefectAwayFromTheExcessIsNone) {
  const TriMesh mesh = CornerFan();
  const MeshMeasures m = Measures(mesh);
  std::vector<double> defect = m.angle_defect;
  // Curvature the three creases do not account for: not three flat sectors.
  defect[0] = (1 + 1.5 * kTrihedralDefectTolerance) * M_PI / 2;
  EXPECT_FALSE(IsTrihedralCorner(mesh, m.face_angle, m.face_angle, kUpper,
                                 defect, kLower, 0));
  defect[0] = (1 + 0.5 * kTrihedralDefectTolerance) * M_PI / 2;
  EXPECT_TRUE(IsTrihedralCorner(mesh, m.face_angle, m.face_angle, kUpper,
                                defect, kLower, 0));
}

TEST(TrihedralCornersTest, ABentSectorIsNone) {
  const TriMesh mesh = CornerFan(0.5);
  const MeshMeasures m = Measures(mesh);
  const int bent = EdgeBetween(mesh, 0, 2);
  ASSERT_GT(m.face_angle[bent] * kTrihedralSectorRatio,
            45 * kRadPerDeg);  // More than a quarter of the creases.
  EXPECT_FALSE(IsTrihedralCorner(mesh, m.face_angle, m.face_angle, kUpper,
                                 m.angle_defect, kLower, 0));
}

TEST(TrihedralCornersTest, ThreeTrianglesAloneProveNothing) {
  MeshArrays arrays;
  arrays.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  arrays.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}};
  const TriMesh mesh = ToTriMesh(arrays);
  const MeshMeasures m = Measures(mesh);
  EXPECT_FALSE(IsTrihedralCorner(mesh, m.face_angle, m.face_angle, kUpper,
                                 m.angle_defect, kLower, 0));
}

// Three triangles at a box corner, each continued by a coplanar triangle
// beyond its far edge; `lift` moves the one beyond the bottom sector off
// its plane.
TriMesh ThreeEdgeCorner(double lift = 0.0) {
  MeshArrays arrays;
  arrays.positions = {{0, 0, 0},    {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                      {1, 1, lift}, {0, 1, 1}, {1, 0, 1}};
  arrays.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 1, 3},
                      {1, 2, 4}, {2, 3, 5}, {3, 1, 6}};
  return ToTriMesh(arrays);
}

TEST(TrihedralCornersTest, ThreeEdgesCountWithFlatSectorsBeyond) {
  const TriMesh mesh = ThreeEdgeCorner();
  const MeshMeasures m = Measures(mesh);
  ASSERT_EQ(mesh.valence(TriMesh::VertexHandle(0)), 3u);
  EXPECT_NEAR(m.angle_defect[0], M_PI / 2, 1e-9);
  EXPECT_FALSE(IsTrihedralCorner(mesh, m.face_angle, m.face_angle, kUpper,
                                 m.angle_defect, kLower, 0));
  EXPECT_TRUE(IsTrihedralCorner(mesh, m.face_angle, m.face_angle, kUpper,
                                m.angle_defect, kLower, 0, true));
  // A sector bending beyond its triangle: no evidence of flat sectors.
  const TriMesh bent = ThreeEdgeCorner(-0.5);
  const MeshMeasures b = Measures(bent);
  ASSERT_GT(b.face_angle[EdgeBetween(bent, 1, 2)] * kTrihedralSectorRatio,
            90 * kRadPerDeg);
  EXPECT_FALSE(IsTrihedralCorner(bent, b.face_angle, b.face_angle, kUpper,
                                 b.angle_defect, kLower, 0, true));
  // Three triangles with nothing beyond them still prove nothing.
  MeshArrays bare;
  bare.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  bare.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 1, 3}};
  const TriMesh open = ToTriMesh(bare);
  const MeshMeasures o = Measures(open);
  EXPECT_FALSE(IsTrihedralCorner(open, o.face_angle, o.face_angle, kUpper,
                                 o.angle_defect, kLower, 0, true));
}

TEST(TrihedralCornersTest, TwoOrFourCreasesAreNone) {
  const TriMesh mesh = CornerFan();
  const MeshMeasures m = Measures(mesh);
  std::vector<double> crease = m.face_angle;
  crease[EdgeBetween(mesh, 0, 5)] = 0;  // The z crease taken for a facet.
  EXPECT_FALSE(IsTrihedralCorner(mesh, crease, m.face_angle, kUpper,
                                 m.angle_defect, kLower, 0));
  crease = m.face_angle;
  crease[EdgeBetween(mesh, 0, 2)] = 50 * kRadPerDeg;
  EXPECT_FALSE(IsTrihedralCorner(mesh, crease, m.face_angle, kUpper,
                                 m.angle_defect, kLower, 0));
}

TEST(TrihedralCornersTest, MarksTheEndsOfCrispPiecesOnly) {
  const TriMesh mesh = CornerFan();
  const MeshMeasures m = Measures(mesh);
  Subcurve crisp;  // The x crease, from the corner out.
  crisp.vertices = {0, 1};
  crisp.edges = {EdgeBetween(mesh, 0, 1)};
  Subcurve soft = crisp;  // The same piece seen with a soft edge.
  std::vector<Subcurve> pieces = {crisp};
  MarkTrihedralCorners(mesh, m.face_angle, m.face_angle, kUpper, m.angle_defect,
                       kLower, pieces);
  EXPECT_TRUE(pieces[0].corner_front);
  // A ring vertex: its boundary edges' pi is no side of a triangle.
  EXPECT_FALSE(pieces[0].corner_back);
  std::vector<double> crease = m.face_angle;
  crease[soft.edges[0]] = 39 * kRadPerDeg;
  pieces = {soft};
  MarkTrihedralCorners(mesh, crease, m.face_angle, kUpper, m.angle_defect,
                       kLower, pieces);
  EXPECT_FALSE(pieces[0].corner_front);
}

// A chamfer's end on a sloped face, as a gusset's 1 mm 45-degree chamfer
// meets the end of its 45-degree slope on the leg: the slope, the chamfer
// and the leg top meet in creases of 45, 45 and 60 degrees, flat sectors
// (a flat edge in each; the leg top's sector is reflex, two), and the
// defect is their excess, 19.47 degrees: under theta_l, over the small
// corners' floor.
TEST(TrihedralCornersTest, ASmallChamferCornerNeedsTheSmallFloor) {
  const double r = std::sqrt(0.5);
  MeshArrays arrays;
  arrays.positions = {{0, 0, 0},        {-1, 0, 0},     {-1, -r, r}, {0, -r, r},
                      {0.5, -2 * r, r}, {1, -2 * r, 0}, {1, 0, 0},   {0, 1, 0}};
  for (uint32_t k = 1; k <= 7; ++k) {
    arrays.triangles.push_back({0, k, k % 7 + 1});
  }
  const TriMesh mesh = ToTriMesh(arrays);
  const MeshMeasures m = Measures(mesh);
  EXPECT_NEAR(std::fabs(m.angle_defect[0]) / kRadPerDeg, 19.47, 0.01);
  EXPECT_NEAR(m.face_angle[EdgeBetween(mesh, 0, 1)] / kRadPerDeg, 45, 1e-6);
  EXPECT_NEAR(m.face_angle[EdgeBetween(mesh, 0, 3)] / kRadPerDeg, 45, 1e-6);
  EXPECT_NEAR(m.face_angle[EdgeBetween(mesh, 0, 5)] / kRadPerDeg, 60, 1e-6);
  EXPECT_FALSE(IsTrihedralCorner(mesh, m.face_angle, m.face_angle, kUpper,
                                 m.angle_defect, kLower, 0));
  EXPECT_TRUE(IsTrihedralCorner(mesh, m.face_angle, m.face_angle, kUpper,
                                m.angle_defect,
                                kSmallCornerDefectDeg * kRadPerDeg, 0));
  // Bend the chamfer's sector: the excess no longer vouches for it.
  arrays.positions[4][2] += 0.2;
  const TriMesh bent = ToTriMesh(arrays);
  const MeshMeasures mb = Measures(bent);
  EXPECT_FALSE(IsTrihedralCorner(bent, mb.face_angle, mb.face_angle, kUpper,
                                 mb.angle_defect,
                                 kSmallCornerDefectDeg * kRadPerDeg, 0));
}

}  // namespace
}  // namespace ridgeline
