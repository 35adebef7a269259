// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/sector_corners.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/detect.h"
#include "core/measures.h"
#include "core/trihedral_corners.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const double kFloor = 8 * kRadPerDeg;  // The defect floor the curves pass.

using P3 = std::array<double, 3>;

// A cube of side `side` chamfered by `d` at 45 degrees on every edge, as a
// CAD kernel exports it: 6 face rectangles, 12 chamfer strips and 8 corner
// triangles, each face a fan of its own corners (so a chamfer line is one
// mesh edge, and some corner vertices have no edge but the four creases).
// Every vertex meets two 45-degree chamfer lines and two 35.3-degree edges
// of its corner triangle, with 30 degrees of defect.
MeshArrays ChamferedCube(double side, double d) {
  MeshArrays m;
  for (int c = 0; c < 8; ++c) {
    for (int a = 0; a < 3; ++a) {
      P3 p;
      for (int b = 0; b < 3; ++b) {
        const bool high = (c >> b) & 1;
        p[b] = b == a ? (high ? side : 0.0) : (high ? side - d : d);
      }
      m.positions.push_back(p);
    }
  }
  // Each face is the set of points farthest along one of the 26 directions.
  for (int i = 0; i < 27; ++i) {
    const P3 n = {double(i % 3 - 1), double(i / 3 % 3 - 1), double(i / 9 - 1)};
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) continue;
    auto along = [&](const P3& p) {
      return n[0] * p[0] + n[1] * p[1] + n[2] * p[2];
    };
    double best = -1e300;
    for (const P3& p : m.positions) best = std::max(best, along(p));
    std::vector<uint32_t> face;
    P3 mid = {0, 0, 0};
    for (uint32_t k = 0; k < m.positions.size(); ++k) {
      if (along(m.positions[k]) < best - 1e-9) continue;
      face.push_back(k);
      for (int b = 0; b < 3; ++b) mid[b] += m.positions[k][b];
    }
    for (double& x : mid) x /= static_cast<double>(face.size());
    // Counterclockwise about n: by angle in a basis (u, n x u) of the face.
    const OpenMesh::Vec3d nn(n[0], n[1], n[2]);
    const OpenMesh::Vec3d o(mid[0], mid[1], mid[2]);
    const auto& q = m.positions[face[0]];
    const OpenMesh::Vec3d u = OpenMesh::Vec3d(q[0], q[1], q[2]) - o;
    const OpenMesh::Vec3d w = OpenMesh::cross(nn, u);
    auto angle = [&](uint32_t k) {
      const auto& p = m.positions[k];
      const OpenMesh::Vec3d r = OpenMesh::Vec3d(p[0], p[1], p[2]) - o;
      return std::atan2(OpenMesh::dot(r, w), OpenMesh::dot(r, u));
    };
    std::sort(face.begin(), face.end(),
              [&](uint32_t a, uint32_t b) { return angle(a) < angle(b); });
    for (size_t k = 1; k + 1 < face.size(); ++k) {
      m.triangles.push_back({face[0], face[k], face[k + 1]});
    }
  }
  return m;
}

MeshMeasures Measures(const TriMesh& mesh) {
  auto m = ComputeMeasures(mesh, std::vector<bool>(mesh.n_edges(), false));
  EXPECT_TRUE(m.ok());
  return *m;
}

TEST(SectorCornersTest, SphericalPolygonAreaOfKnownPolygons) {
  const std::vector<OpenMesh::Vec3d> octant = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_NEAR(SphericalPolygonArea(octant), M_PI / 2, 1e-12);
  const std::vector<OpenMesh::Vec3d> back = {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}};
  EXPECT_NEAR(SphericalPolygonArea(back), -M_PI / 2, 1e-12);
  // Half the northern hemisphere: the pole and three points of the equator
  // spanning 180 degrees enclose a lune of pi.
  const std::vector<OpenMesh::Vec3d> lune = {
      {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  EXPECT_NEAR(SphericalPolygonArea(lune), M_PI, 1e-12);
}

TEST(SectorCornersTest, EveryCornerOfAChamferedCubeIsOne) {
  const TriMesh mesh = ToTriMesh(ChamferedCube(40, 3));
  ASSERT_EQ(mesh.n_vertices(), 24u);
  ASSERT_EQ(mesh.n_faces(), 44u);
  const MeshMeasures m = Measures(mesh);
  int four_edges = 0;
  for (int v = 0; v < 24; ++v) {
    EXPECT_NEAR(m.angle_defect[v], M_PI / 6, 1e-9) << v;
    four_edges += mesh.valence(TriMesh::VertexHandle(v)) == 4;
    EXPECT_TRUE(IsSectorCorner(mesh, m.face_angle, m.face_angle, m.face_normal,
                               m.angle_defect, kFloor, v))
        << v;
    // Four creases, two below theta_u (40): no trihedral corner.
    EXPECT_FALSE(IsTrihedralCorner(mesh, m.face_angle, m.face_angle,
                                   40 * kRadPerDeg, m.angle_defect, kFloor, v,
                                   true))
        << v;
  }
  // Both kinds of evidence are asked: other edges, and far edges.
  EXPECT_GT(four_edges, 0);
  EXPECT_LT(four_edges, 24);
}

TEST(SectorCornersTest, FlattenedCreasesOrOtherCurvatureAreNone) {
  const TriMesh mesh = ToTriMesh(ChamferedCube(40, 3));
  const MeshMeasures m = Measures(mesh);
  // The corner triangles' edges read as smooth-turning facet lines (a
  // coarse round's): they bend the sectors, which are then not flat.
  std::vector<double> crease = m.face_angle;
  for (double& a : crease) {
    if (a < 40 * kRadPerDeg) a = 0;
  }
  // Curvature the creases do not account for.
  std::vector<double> defect = m.angle_defect;
  for (double& d : defect) d *= 1.5;
  for (int v = 0; v < 24; ++v) {
    EXPECT_FALSE(IsSectorCorner(mesh, crease, m.face_angle, m.face_normal,
                                m.angle_defect, kFloor, v))
        << v;
    EXPECT_FALSE(IsSectorCorner(mesh, m.face_angle, m.face_angle, m.face_normal,
                                defect, kFloor, v))
        << v;
  }
}

TEST(SectorCornersTest, DetectionKeepsTheChamferNetwork) {
  const MeshArrays cube = ChamferedCube(40, 3);
  const auto on = DetectFeatures(cube, DetectOptions{});
  ASSERT_TRUE(on.ok()) << on.status();
  // 24 chamfer lines and 24 corner-triangle edges, a corner at every vertex.
  EXPECT_EQ(on->edges.size(), 48u);
  EXPECT_EQ(on->corners.size(), 24u);
  DetectOptions off;
  off.rules.sector_corners = false;
  // Turned sectors (core/turned_sectors.h) ask the same test where the
  // curve turns sharply, as it does at these corners: off too.
  off.rules.turned_sectors = false;
  const auto without = DetectFeatures(cube, off);
  ASSERT_TRUE(without.ok()) << without.status();
  // Every chamfer line is one edge between two corners of 30 degrees of
  // defect: short-false without the rule, and nothing else is kept.
  EXPECT_EQ(without->edges.size(), 0u);
}

}  // namespace
}  // namespace ridgeline
