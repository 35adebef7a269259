// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/lone_crease.h"

#include <cmath>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kFace{40 * kRadPerDeg, 20 * kRadPerDeg, 4};

// The vertical edge at profile corner i of a PrismMesh with k corners: one
// mesh edge from the bottom to the top, as a CAD export meshes it.
Subcurve Vertical(const TriMesh& mesh, int k, int i) {
  Subcurve s;
  s.vertices = {i, k + i};
  s.edges = {EdgeBetween(mesh, i, k + i)};
  return s;
}

bool Lone(const MeshArrays& arrays, int corner) {
  const TriMesh mesh = ToTriMesh(arrays);
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  const GrowingThresholds growing(mesh, m.face_angle, kFace, nullptr);
  const int k = static_cast<int>(arrays.positions.size() - 2) / 2;
  return IsLoneCrease(mesh, Vertical(mesh, k, corner), m.face_angle, growing);
}

TEST(LoneCreaseTest, ARightAngledEdgeOfOneMeshEdgeIsLone) {
  // A box 10 x 10 x 4: each vertical edge is one 90-degree mesh edge, its
  // like edges a whole side (10) away, further than it is long.
  EXPECT_TRUE(Lone(PrismMesh({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 4.0), 0));
  // A column 4 x 4 x 10: its like edges are nearer than it is long, as a
  // thin rib's are; it stays to the edge count.
  EXPECT_FALSE(Lone(PrismMesh({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, 10.0), 0));
}

TEST(LoneCreaseTest, TheTwoEdgesOfANarrowEndArePaired) {
  // A thin wall 10 x 0.2, 5 high: the two vertical edges of each end lie
  // 0.2 apart, nearer than they are long, and bend the same way.
  const MeshArrays wall =
      PrismMesh({{0, 0}, {10, 0}, {10, 0.2}, {0, 0.2}}, 5.0);
  EXPECT_FALSE(Lone(wall, 0));
  // A plate 10 x 10, 0.5 thick: its like edges lie a whole side away.
  const MeshArrays plate = PrismMesh({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 0.5);
  EXPECT_TRUE(Lone(plate, 0));
}

TEST(LoneCreaseTest, EdgesBelowTheSmoothLimitAreNotLone) {
  // An octagonal plate: 45-degree edges, theta_u-strong but shallow
  // enough to be a coarse cylinder's facet lines.
  EXPECT_FALSE(Lone(PrismMesh(RegularPolygon(8), 0.5), 0));
}

TEST(LoneCreaseTest, AFoldedFacetIsNoLine) {
  // A spike: a flat square with its middle vertex pulled far up.
  MeshArrays spike = HeightFieldMesh(
      [](double x, double y) {
        return std::abs(x) < 1e-9 && std::abs(y) < 1e-9 ? 5.0 : 0.0;
      },
      2);
  const TriMesh mesh = ToTriMesh(spike);
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  const GrowingThresholds growing(mesh, m.face_angle, kFace, nullptr);
  // Every edge at the spike's apex (vertex 4 of the 3 x 3 grid) is steep,
  // and so are the rim edges of its faces: folded facets all round.
  int steep = 0;
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(4))) {
    Subcurve s;
    s.vertices = {4, mesh.to_vertex_handle(h).idx()};
    s.edges = {mesh.edge_handle(h).idx()};
    if (m.face_angle[s.edges[0]] < kSmoothMaxDeg * kRadPerDeg) continue;
    ++steep;
    EXPECT_FALSE(IsLoneCrease(mesh, s, m.face_angle, growing));
  }
  EXPECT_GT(steep, 0);
}

// A floor (z = 0) and a wall (y = 0) meeting along the x axis from A to B,
// with a mesher's sliver A-B-M folded between them: M lies 0.02 off the
// crease, so the floor meets the sliver along A-B at 135 degrees and the
// wall meets it along A-M-B at 45. The sliver's three edges are all
// theta_u-strong, as a spike's are.
MeshArrays FoldedSliverAlongACrease() {
  MeshArrays m;
  const double d = 0.02;
  m.positions = {{0, 0, 0}, {4, 0, 0}, {2, d, d}, {0, 3, 0},
                 {4, 3, 0}, {0, 0, 3}, {2, 0, 3}, {4, 0, 3}};
  // A B M F1 F2 W1 Wm W2
  m.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 0, 2}, {2, 0, 5},
                 {2, 5, 6}, {2, 6, 7}, {2, 7, 1}};
  return m;
}

// Whether the straight path a-...-b (vertices in order) is a lone crease.
bool PathIsLone(const MeshArrays& arrays, const std::vector<int>& path) {
  const TriMesh mesh = ToTriMesh(arrays);
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  const GrowingThresholds growing(mesh, m.face_angle, kFace, nullptr);
  Subcurve s;
  s.vertices = path;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    s.edges.push_back(EdgeBetween(mesh, path[i], path[i + 1]));
  }
  return IsLoneCrease(mesh, s, m.face_angle, growing);
}

TEST(LoneCreaseTest, AFoldedSliverLiesAlongItsCreaseWholeAndSplit) {
  const MeshArrays whole = FoldedSliverAlongACrease();
  // A-B, one edge: the sliver it lies in is folded on all three edges but
  // is no spike: its vertices lie on one line.
  EXPECT_TRUE(PathIsLone(whole, {0, 1}));
  // Split 1-to-4, A-B is two halves through its midpoint; each lies in a
  // quarter of the sliver, a sliver too, whose third edge is flat.
  const SubdividedMesh split = MidpointSubdivide(whole);
  const int mid = static_cast<int>(split.midpoint.at(VertexPair(0, 1)));
  EXPECT_TRUE(PathIsLone(split.mesh, {0, mid, 1}));
}

TEST(LoneCreaseTest, AnIsolatedFoldedSliverIsNoCrease) {
  // A flat square with a sliver standing on it, its apex M 0.1 above the
  // middle of its base A-B (a 169-degree corner): its three edges are
  // about 90 degrees, and its base meets no crease but the sliver's own
  // edges.
  MeshArrays m;
  // A B M C D E F: the square's corners C-F, the sliver A-B-M.
  m.positions = {{1, 2, 0}, {3, 2, 0}, {2, 2, 0.1}, {0, 0, 0},
                 {4, 0, 0}, {4, 4, 0}, {0, 4, 0}};
  m.triangles = {{3, 4, 1}, {3, 1, 0}, {4, 5, 1}, {0, 1, 2},
                 {1, 5, 2}, {2, 5, 6}, {0, 2, 6}, {3, 0, 6}};
  EXPECT_FALSE(PathIsLone(m, {0, 1}));
}

// Lone heads on a box 10 x 10 x 4 (PrismMesh: bottom corners 0-3, top
// corners 4-7, the top's centre 9; side i's diagonal runs from i to the
// next corner's top). Each piece starts at bottom corner 0 and goes up its
// 90-degree vertical (0 to 4), as a pocket's corner line leaves its floor.
Subcurve Path(const TriMesh& mesh, const std::vector<int>& vertices) {
  Subcurve s;
  s.vertices = vertices;
  for (size_t i = 0; i + 1 < vertices.size(); ++i) {
    s.edges.push_back(EdgeBetween(mesh, vertices[i], vertices[i + 1]));
  }
  return s;
}

bool Head(const MeshArrays& arrays, const std::vector<int>& known_vertices,
          const std::vector<int>& path,
          const std::vector<int>& noisy_vertices = {}) {
  const TriMesh mesh = ToTriMesh(arrays);
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  std::vector<uint8_t> noisy(mesh.n_vertices(), 0);
  for (int v : noisy_vertices) noisy[v] = 1;
  const GrowingThresholds growing(mesh, m.face_angle, kFace, &noisy);
  std::vector<uint8_t> known(mesh.n_vertices(), 0);
  for (int v : known_vertices) known[v] = 1;
  return IsLoneHead(mesh, Path(mesh, path), m.face_angle, growing, known);
}

TEST(LoneCreaseTest, ALoneLineFromAKnownEndThatFadesIsALoneHead) {
  const MeshArrays box = PrismMesh({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 4.0);
  // Up the vertical, then flat into the top's centre: the line fades.
  const std::vector<int> fading = {0, 4, 9};
  EXPECT_TRUE(Head(box, {0}, fading));
  // Either way round: the known end may be the piece's back.
  EXPECT_TRUE(Head(box, {0}, {9, 4, 0}));
  // From no known end, or from the tail's end (its first edge is flat).
  EXPECT_FALSE(Head(box, {}, fading));
  EXPECT_FALSE(Head(box, {9}, fading));
  // A piece of one edge, all head, is IsLoneCrease's to judge.
  EXPECT_FALSE(Head(box, {0}, {0, 4}));
  // Sharp to its end (on along the top's 90-degree edge): no fade.
  EXPECT_FALSE(Head(box, {0}, {0, 4, 5}));
  // Flat across side 3's diagonal, then sharp again along the bottom edge
  // 3-2 before going flat into the bottom's centre: its angle rises again,
  // as noise's does, and a line running out into a blend's does not.
  EXPECT_FALSE(Head(box, {0}, {0, 4, 3, 2, 8}));
  // An end on noisy ground: left to the edge count.
  EXPECT_FALSE(Head(box, {0}, fading, {9}));
  // A column's vertical has its like edges nearer than it is long: paired.
  EXPECT_FALSE(
      Head(PrismMesh({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, 10.0), {0}, fading));
}

}  // namespace
}  // namespace ridgeline
