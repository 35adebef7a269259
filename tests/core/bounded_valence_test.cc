// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/bounded_valence.h"

#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// The centre of a 9-gon fan has 9 outgoing halfedges, a rim vertex 3 (its
// two rim neighbours and the centre).
TEST(BoundedValenceTest, ComparesTheStarWithTheBound) {
  const TriMesh mesh = ToTriMesh(DiskMesh(9));
  const TriMesh::VertexHandle centre(0), rim(1);
  EXPECT_TRUE(ValenceAbove(mesh, centre, 8));
  EXPECT_FALSE(ValenceAbove(mesh, centre, 9));
  EXPECT_TRUE(ValenceAbove(mesh, rim, 2));
  EXPECT_FALSE(ValenceAbove(mesh, rim, 3));
  EXPECT_TRUE(ValenceAbove(mesh, centre, 0));
}

}  // namespace
}  // namespace ridgeline
