// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/far_rims.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

// A knob's top: a disk of radius 9 in k rim edges, fanned from its first
// rim vertex as CAD exports fan a planar face; a cone falling 15 degrees
// from it out to radius 15, where it meets a vertical wall at 75 degrees;
// the wall 5 high, closed by a bottom fan. The rim reads 15 degrees; across
// the disk its own far rim, 18 away, as sharp; across the cone the wall's
// crease, 6.2 away: the two sides' widths within a factor 3 of each other.
MeshArrays ConeTopDisk(int k) {
  const double drop = 6 * std::tan(15 * kRadPerDeg);
  return SteppedDiskMesh(k, 9, 0, 15, -drop, -5);
}

// How many crisp edges lie on the top rim (both ends at z = 0, at the
// rim's radius 9 or, split, its edges' midpoints: 9 cos(pi / k)).
int CrispRimEdges(const MeshArrays& arrays, int k, bool far_rims) {
  const TriMesh mesh = ToTriMesh(arrays);
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  // The rules as the detector runs them (DetectOptions::Rules' defaults),
  // far_rims as asked.
  ContrastRules rules{true, true, true, true, true, true};
  rules.far_rims = far_rims;
  const EdgeContrast c = ClassifyEdgeContrast(mesh, m, m.face_angle, kFace,
                                              nullptr, nullptr, nullptr, rules)
                             .value();
  int n = 0;
  for (int e : c.crisp) {
    const auto eh = OpenMesh::make_smart(TriMesh::EdgeHandle(e), mesh);
    bool on_rim = true;
    for (const auto& p : {mesh.point(eh.v0()), mesh.point(eh.v1())}) {
      on_rim = on_rim && std::fabs(p[2]) < 1e-9 &&
               std::hypot(p[0], p[1]) > 9 * std::cos(M_PI / k) - 1e-6;
    }
    n += on_rim;
  }
  return n;
}

TEST(FarRimsTest, ADisksRimIsCrispThoughItsFarRimIsAsSharp) {
  for (int k : {24, 32}) {
    EXPECT_EQ(CrispRimEdges(ConeTopDisk(k), k, false), 0) << k;
    EXPECT_EQ(CrispRimEdges(ConeTopDisk(k), k, true), k) << k;
  }
}

TEST(FarRimsTest, ADisksRimIsCrispSplitOneToFour) {
  // Split, each rim edge is two halves of one straight line, as long as
  // the edge was: the band is as many line lengths wide as before.
  const MeshArrays split = MidpointSubdivide(ConeTopDisk(32)).mesh;
  EXPECT_EQ(CrispRimEdges(split, 32, false), 0);
  EXPECT_EQ(CrispRimEdges(split, 32, true), 64);
}

TEST(FarRimsTest, NeedsASharpCreaseCloseOnTheOtherSide) {
  // A low coarse cylinder (a washer's wall, 0.1 high, facets 0.39 wide):
  // its facet lines see like lines across bands four line lengths wide on
  // both sides, and neither side is a sharp crease: no far rim.
  const TriMesh mesh = ToTriMesh(PrismMesh(RegularPolygon(16), 0.1));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const edge_across::Neighbour facet_line{0, 22.5 * kRadPerDeg, 0.39};
  const edge_across::Neighbour rim{1, 90 * kRadPerDeg, 0.39};
  int vertical = -1;
  for (auto e : mesh.edges()) {
    const auto p = mesh.point(e.v0()), q = mesh.point(e.v1());
    if (std::fabs(p[0] - q[0]) < 1e-12 && std::fabs(p[1] - q[1]) < 1e-12) {
      vertical = e.idx();
      break;
    }
  }
  ASSERT_GE(vertical, 0);
  EXPECT_FALSE(FarAcrossPlane(mesh, m.face_angle, vertical, facet_line,
                              facet_line, 40 * kRadPerDeg, false));
  // The same band beside a sharp crease is a plane's far side.
  EXPECT_TRUE(FarAcrossPlane(mesh, m.face_angle, vertical, facet_line, rim,
                             40 * kRadPerDeg, false));
  // Not when the band is narrower than kFarRimAspect line lengths.
  const edge_across::Neighbour near{0, 22.5 * kRadPerDeg, 0.2};
  EXPECT_FALSE(FarAcrossPlane(mesh, m.face_angle, vertical, near, rim,
                              40 * kRadPerDeg, false));
}

}  // namespace
}  // namespace ridgeline
