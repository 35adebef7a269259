// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/geometric_order.h"

#include <cstdint>
#include <vector>

#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// `arrays` with its vertices numbered backwards: the same surface.
MeshArrays Renumbered(const MeshArrays& arrays, std::vector<int>& new_id) {
  const int n = static_cast<int>(arrays.positions.size());
  new_id.resize(n);
  MeshArrays out;
  for (int v = n - 1; v >= 0; --v) {
    new_id[v] = static_cast<int>(out.positions.size());
    out.positions.push_back(arrays.positions[v]);
  }
  for (const auto& t : arrays.triangles) {
    out.triangles.push_back({static_cast<uint32_t>(new_id[t[0]]),
                             static_cast<uint32_t>(new_id[t[1]]),
                             static_cast<uint32_t>(new_id[t[2]])});
  }
  return out;
}

TEST(GeometricOrderTest, FewerEdgesComeFirst) {
  const TriMesh cone = ToTriMesh(ConeMesh(12, 1.0));
  // Rim vertex 1 has 4 edges, the apex 0 has 12.
  EXPECT_TRUE(VertexBeforeByGeometry(cone, 1, 0));
  EXPECT_FALSE(VertexBeforeByGeometry(cone, 0, 1));
}

TEST(GeometricOrderTest, EqualValenceTiesByTheLongerLongestEdge) {
  const TriMesh cone = ToTriMesh(ConeMesh(12, 1.0));
  const int centre = 13;  // 12 edges of length 1; the apex's are sqrt 2.
  EXPECT_TRUE(VertexBeforeByGeometry(cone, 0, centre));
  EXPECT_FALSE(VertexBeforeByGeometry(cone, centre, 0));
}

TEST(GeometricOrderTest, VertexOrderIsStrictAndIgnoresNumbering) {
  const MeshArrays arrays = CubeMesh(3);
  std::vector<int> new_id;
  const TriMesh mesh = ToTriMesh(arrays);
  const TriMesh renumbered = ToTriMesh(Renumbered(arrays, new_id));
  const int n = static_cast<int>(mesh.n_vertices());
  for (int a = 0; a < n; ++a) {
    EXPECT_FALSE(VertexBeforeByGeometry(mesh, a, a));
    for (int b = a + 1; b < n; ++b) {
      const bool before = VertexBeforeByGeometry(mesh, a, b);
      EXPECT_NE(before, VertexBeforeByGeometry(mesh, b, a)) << a << " " << b;
      EXPECT_EQ(before,
                VertexBeforeByGeometry(renumbered, new_id[a], new_id[b]))
          << a << " " << b;
    }
  }
}

TEST(GeometricOrderTest, EdgeOrderPutsLongerFirstAndIgnoresNumbering) {
  const MeshArrays arrays = CubeMesh(2);
  std::vector<int> new_id;
  const TriMesh mesh = ToTriMesh(arrays);
  const TriMesh renumbered = ToTriMesh(Renumbered(arrays, new_id));
  auto length = [&](int e) {
    return mesh.calc_edge_length(TriMesh::EdgeHandle(e));
  };
  auto copy = [&](int e) {
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    return EdgeBetween(renumbered, new_id[mesh.from_vertex_handle(h).idx()],
                       new_id[mesh.to_vertex_handle(h).idx()]);
  };
  const int n = static_cast<int>(mesh.n_edges());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const bool before = EdgeBeforeByGeometry(mesh, a, b);
      if (length(a) > length(b) + 1e-12) {
        EXPECT_TRUE(before);
      }
      EXPECT_NE(before, EdgeBeforeByGeometry(mesh, b, a));
      EXPECT_EQ(before, EdgeBeforeByGeometry(renumbered, copy(a), copy(b)));
    }
  }
}

}  // namespace
}  // namespace ridgeline
