// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/straight_lines.h"

#include <algorithm>

#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// A cube vertex of CubeMesh: every coordinate 0 or 1.
bool IsCorner(const TriMesh::Point& p) {
  for (int k = 0; k < 3; ++k) {
    if (p[k] != 0 && p[k] != 1) return false;
  }
  return true;
}

// How many coordinates are 0 or 1: 2 on a cube edge, 1 inside a face.
int OnSides(const TriMesh::Point& p) {
  int n = 0;
  for (int k = 0; k < 3; ++k) n += p[k] == 0 || p[k] == 1;
  return n;
}

// On a grid cube the vertices inside the 12 edges are line points, each
// line ending at two corners; the corners and the face vertices are not.
TEST(StraightLinesTest, CubeEdgesAreLinesBetweenCorners) {
  const TriMesh mesh = ToTriMesh(CubeMesh(4));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const StraightLines lines = FindStraightLines(mesh, m.face_angle);
  int points = 0;
  for (auto v : mesh.vertices()) {
    const TriMesh::Point p = mesh.point(v);
    const bool inside_edge = !IsCorner(p) && OnSides(p) == 2;
    EXPECT_EQ(lines.line_point[v.idx()] == 1, inside_edge) << v.idx();
    EXPECT_EQ(LineEdgesAt(mesh, m.face_angle, v.idx())[0] >= 0, inside_edge);
    if (!inside_edge) continue;
    ++points;
    for (int end : lines.ends[v.idx()]) {
      EXPECT_TRUE(IsCorner(mesh.point(TriMesh::VertexHandle(end))));
      // The line runs along one axis: the end differs from v in one
      // coordinate.
      int differ = 0;
      for (int k = 0; k < 3; ++k) {
        differ += mesh.point(TriMesh::VertexHandle(end))[k] != p[k];
      }
      EXPECT_EQ(differ, 1);
    }
    EXPECT_NE(lines.ends[v.idx()][0], lines.ends[v.idx()][1]);
  }
  EXPECT_EQ(points, 12 * 3);
}

// From a corner, the neighbour along a cube edge is the next corner (past
// the line points); along a face diagonal it is the grid vertex.
TEST(StraightLinesTest, NeighboursAcrossLookPastLinePoints) {
  const TriMesh mesh = ToTriMesh(CubeMesh(4));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const StraightLines lines = FindStraightLines(mesh, m.face_angle);
  for (auto v : mesh.vertices()) {
    if (!IsCorner(mesh.point(v))) continue;
    int corners = 0;
    for (auto h : mesh.voh_range(v)) {
      const int u = lines.NeighbourAcross(mesh, h);
      const int along =
          AlongLine(mesh, m.face_angle, v.idx(), mesh.edge_handle(h).idx());
      EXPECT_EQ(u, along);
      if (IsCorner(mesh.point(TriMesh::VertexHandle(u)))) {
        ++corners;
        EXPECT_GT(m.face_angle[mesh.edge_handle(h).idx()], 1.0);
      } else {
        EXPECT_EQ(u, mesh.to_vertex_handle(h).idx());
      }
    }
    EXPECT_EQ(corners, 3);
  }
}

// 1-to-4 subdivision splits every edge at a line point (bent edges) or a
// flat vertex (flat ones): the cube's corners stay no line points, and the
// midpoints of its ridges are line points ending where the ridge's line
// did.
TEST(StraightLinesTest, SubdivisionMidpointsOfRidgesAreLinePoints) {
  const MeshArrays cube = CubeMesh(2);
  const SubdividedMesh fine = MidpointSubdivide(cube);
  const TriMesh coarse_mesh = ToTriMesh(cube), mesh = ToTriMesh(fine.mesh);
  const MeshMeasures mc = ComputeMeasures(coarse_mesh, {}).value();
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const StraightLines before = FindStraightLines(coarse_mesh, mc.face_angle);
  const StraightLines after = FindStraightLines(mesh, m.face_angle);
  for (size_t v = 0; v < cube.positions.size(); ++v) {
    EXPECT_EQ(before.line_point[v], after.line_point[v]) << v;
  }
  for (const auto& [edge, mid] : fine.midpoint) {
    const int e = EdgeBetween(coarse_mesh, edge.first, edge.second);
    const bool ridge = mc.face_angle[e] > 1.0;
    EXPECT_EQ(after.line_point[mid] == 1, ridge) << mid;
    if (!ridge) continue;
    std::array<int, 2> ends = after.ends[mid];
    std::sort(ends.begin(), ends.end());
    for (int end : ends) {
      EXPECT_TRUE(IsCorner(mesh.point(TriMesh::VertexHandle(end))));
      EXPECT_LT(end, static_cast<int>(cube.positions.size()));
    }
  }
}

// A vertex where a crease turns is no line point, however flat the rest.
TEST(StraightLinesTest, TurningCreasesAreNoLines) {
  const TriMesh mesh = ToTriMesh(PrismMesh(RegularPolygon(12), 1.0));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const StraightLines lines = FindStraightLines(mesh, m.face_angle);
  for (auto v : mesh.vertices()) {
    EXPECT_EQ(lines.line_point[v.idx()], 0) << v.idx();
  }
}

}  // namespace
}  // namespace ridgeline
