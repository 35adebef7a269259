// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/edge_across.h"

#include <cmath>
#include <utility>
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

// An open square tube along z, one unit across and `height` tall, every
// edge flat but the corner line 0-4: the walk across the band goes round
// the whole section and back to that line.
TEST(EdgeAcrossTest, AWalkRoundAClosedSectionFindsTheEdgeAsWideAsItWent) {
  MeshArrays m;
  const double height = 0.5;
  for (double z : {0.0, height}) {
    m.positions.push_back({0, 0, z});
    m.positions.push_back({1, 0, z});
    m.positions.push_back({1, 1, z});
    m.positions.push_back({0, 1, z});
  }
  for (uint32_t i = 0; i < 4; ++i) {
    const uint32_t j = (i + 1) % 4;
    m.triangles.push_back({i, j, j + 4});
    m.triangles.push_back({i, j + 4, i + 4});
  }
  const TriMesh mesh = ToTriMesh(m);
  const int corner = EdgeBetween(mesh, 0, 4);
  for (const auto& [a, b] : {std::pair{0, 4}, std::pair{4, 0}}) {
    const Neighbour side = SideOf(mesh, a, b, corner, false);
    EXPECT_EQ(side.edge, corner);
    // The far corner of the section lies sqrt(2) from the line; at width 0
    // the line was a strip (smooth-turning) however short.
    EXPECT_GT(side.width, 1.0);
  }
}

}  // namespace
}  // namespace ridgeline
