// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/edge_across.h"

#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

using edge_across::Across;
using edge_across::Neighbour;

// What lies across the edge a -> b on the side of its face, every edge
// flat but `sharp`, which reads 15 degrees.
Neighbour SideOf(const TriMesh& mesh, int a, int b, int sharp,
                 bool along_faces) {
  std::vector<double> angle(mesh.n_edges(), 0.0);
  angle[sharp] = 15 * kRadPerDeg;
  const auto h =
      mesh.find_halfedge(TriMesh::VertexHandle(a), TriMesh::VertexHandle(b));
  const OpenMesh::Vec3d dir = (mesh.point(mesh.to_vertex_handle(h)) -
                               mesh.point(mesh.from_vertex_handle(h)))
                                  .normalized();
  return Across(mesh, angle, angle, h, dir,
                std::cos(kAcrossMaxDeg * kRadPerDeg), 15 * kRadPerDeg,
                /*noisy=*/false, along_faces);
}

// Five edges of a 26-gon's arc, its disk fanned from the arc's first
// vertex, as a CAD export fans a planar face from its boundary: the face
// beside rim edge 0-1 holds rim edge 1-2, the circle going on.
TriMesh FannedArc() {
  MeshArrays m;
  for (int i = 0; i <= 5; ++i) {
    const double t = 2 * M_PI * i / 26;
    m.positions.push_back({std::cos(t), std::sin(t), 0});
  }
  for (uint32_t i = 1; i + 1 <= 5; ++i) m.triangles.push_back({0, i, i + 1});
  return ToTriMesh(m);
}

TEST(EdgeAcrossTest, TheCircleGoingOnIsARivalOnlyWithoutAlongFaces) {
  const TriMesh mesh = FannedArc();
  const int next_rim = EdgeBetween(mesh, 1, 2);
  // The face (0, 1, 2) lies inside the arc, on the left of 0 -> 1.
  EXPECT_EQ(SideOf(mesh, 0, 1, next_rim, false).edge, next_rim);
  EXPECT_NE(SideOf(mesh, 0, 1, next_rim, true).edge, next_rim);
}

TEST(EdgeAcrossTest, AStripsOtherLineIsStillAcross) {
  // One quad (0, 1, 3, 2) of a chamfer strip: 0-1 and 2-3 its two lines.
  MeshArrays m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.triangles = {{0, 1, 3}, {0, 3, 2}};
  const TriMesh mesh = ToTriMesh(m);
  const int other_line = EdgeBetween(mesh, 2, 3);
  EXPECT_EQ(SideOf(mesh, 0, 1, other_line, false).edge, other_line);
  EXPECT_EQ(SideOf(mesh, 0, 1, other_line, true).edge, other_line);
}

}  // namespace
}  // namespace ridgeline
