// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/smooth_folds.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/angles.h"
#include "core/measures.h"
#include "core/mesh_file_reader.h"
#include "gtest/gtest.h"
#include "tests/fixtures/jittered_grid.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr int kHalf = 5;  // Columns and rows either side of x = 0, y = 0.
constexpr double kThetaU = DegToRad(40);

// A fixed jitter in [-1, 1] from two integers and a salt.
double Jitter(int i, int j, int k) {
  const double v = std::sin(31.4159 * i + 17.171 * j + 53.1 * k) * 24634.6;
  return 2 * (v - std::floor(v)) - 1;
}

// A roof z = -slope |x| over a cylinder z = -0.3 x^2 / 2 - 0.2 y^2 / 2 on a
// unit grid whose vertices move by up to a third of the spacing (those of
// the ridge x = 0 along y only), every vertex on the surface, each square
// cut by the diagonal the jitter picks: badly shaped triangles whose facets
// fold by tens of degrees. slope 0: one smooth surface; else a crease of
// 2 atan(slope) along x = 0.
MeshArrays Roof(double slope) {
  return JitteredGrid(kHalf, Jitter, [slope](double x, double y) {
    return -slope * std::fabs(x) - 0.15 * x * x - 0.1 * y * y;
  });
}

// The edges of `mesh` with both ends on the ridge x = 0.
std::vector<int> RidgeEdges(const TriMesh& mesh) {
  std::vector<int> ridge;
  for (TriMesh::EdgeHandle e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    if (mesh.point(mesh.from_vertex_handle(h))[0] == 0 &&
        mesh.point(mesh.to_vertex_handle(h))[0] == 0) {
      ridge.push_back(e.idx());
    }
  }
  return ridge;
}

// The edge of `mesh` between the vertices at `a` and `b`; -1 if none.
int EdgeAt(const TriMesh& mesh, const std::map<std::array<float, 3>, int>& ids,
           const std::array<float, 3>& a, const std::array<float, 3>& b) {
  const auto ia = ids.find(a), ib = ids.find(b);
  if (ia == ids.end() || ib == ids.end()) return -1;
  const auto h = mesh.find_halfedge(TriMesh::VertexHandle(ia->second),
                                    TriMesh::VertexHandle(ib->second));
  return h.is_valid() ? mesh.edge_handle(h).idx() : -1;
}

// A kernel mesh under RIDGELINE_TEST_DATA_DIR (`stem` without .stl) and its
// truth: the mesh edges of each B-rep edge, and which edges are sharp.
struct TruthMesh {
  TriMesh mesh;
  std::map<int, std::vector<int>> brep_edges;
  std::vector<uint8_t> sharp;
};

TruthMesh ReadTruthMesh(const std::string& stem) {
  const std::string dir = std::string(RIDGELINE_TEST_DATA_DIR) + stem;
  TruthMesh out;
  const auto arrays = ReadMeshFile(dir + ".stl");
  EXPECT_TRUE(arrays.ok()) << arrays.status();
  if (!arrays.ok()) return out;
  out.mesh = ToTriMesh(*arrays);
  std::map<std::array<float, 3>, int> ids;
  for (auto v : out.mesh.vertices()) {
    const auto p = out.mesh.point(v);
    ids[{static_cast<float>(p[0]), static_cast<float>(p[1]),
         static_cast<float>(p[2])}] = v.idx();
  }
  std::ifstream truth(dir + ".truth");
  std::string line;
  out.sharp.assign(out.mesh.n_edges(), 0);
  while (std::getline(truth, line)) {
    std::istringstream in(line);
    std::string kind;
    std::array<float, 3> a, b;
    double brep_deg, mesh_deg;
    int brep = -1;
    if (!(in >> kind >> a[0] >> a[1] >> a[2] >> b[0] >> b[1] >> b[2] >>
          brep_deg >> mesh_deg >> brep)) {
      continue;
    }
    const int e = EdgeAt(out.mesh, ids, a, b);
    EXPECT_GE(e, 0) << line;
    if (e < 0) continue;
    out.sharp[e] = 1;
    out.brep_edges[brep].push_back(e);
  }
  return out;
}

// tests/data/cad_holdout5's gmsh Delaunay handwheel: the torus rim's facets
// fold by up to 37.8 degrees where the B-rep has no edge. Most of those
// folds fit one smooth surface; no B-rep edge's mesh edges do.
TEST(SmoothFoldsTest, TheHandwheelsRimFoldsSmoothlyAndItsEdgesDoNot) {
  const TruthMesh t = ReadTruthMesh("/cad_holdout5/handwheel_delaunay");
  const MeshMeasures m = *ComputeMeasures(t.mesh, {});
  ASSERT_GE(t.brep_edges.size(), 20u);
  for (const auto& [brep, edges] : t.brep_edges) {
    EXPECT_FALSE(SmoothFoldAlong(t.mesh, m, edges, kThetaU, true)) << brep;
  }
  int folding = 0, smooth = 0, cornered = 0;
  for (TriMesh::EdgeHandle e : t.mesh.edges()) {
    const double deg = m.face_angle[e.idx()] / kRadPerDeg;
    if (t.sharp[e.idx()] || deg < 20 || deg >= 40) continue;
    ++folding;
    smooth += FoldsSmoothly(t.mesh, m, e.idx(), kThetaU, false);
    cornered += FoldsSmoothly(t.mesh, m, e.idx(), kThetaU, true);
  }
  EXPECT_GT(folding, 100);
  EXPECT_GT(smooth * 2, folding);
  // The torus's facet lines go on along the torus: cornered_folds judges
  // nearly all of them as before.
  EXPECT_GE(cornered * 10, smooth * 9);
}

// tests/data/cad_holdout13's hex standoff (angle20 export): each flat meets
// the turned corners at 24.6 degrees along one mesh edge 18.6 long, whose
// line goes on down the end chamfers. Fitted through those points, most
// such edges fold "smoothly"; with cornered_folds none does.
TEST(SmoothFoldsTest, AFlatsBoundaryEndingAtCornersIsNoSmoothFold) {
  const TruthMesh t = ReadTruthMesh("/cad_holdout13/hex_standoff_angle20");
  const MeshMeasures m = *ComputeMeasures(t.mesh, {});
  int lines = 0, smooth = 0, cornered = 0;
  for (const auto& [brep, edges] : t.brep_edges) {
    if (edges.size() != 1) continue;
    const double deg = m.face_angle[edges[0]] / kRadPerDeg;
    if (deg < 24 || deg > 28) continue;
    ++lines;
    smooth += SmoothFoldAlong(t.mesh, m, edges, kThetaU, false);
    cornered += SmoothFoldAlong(t.mesh, m, edges, kThetaU, true);
  }
  EXPECT_EQ(lines, 12);
  EXPECT_GE(smooth, 6);
  EXPECT_EQ(cornered, 0);
}

// The connected components of the graph `edges` make.
std::vector<std::vector<int>> Pieces(const TriMesh& mesh,
                                     const std::vector<int>& edges) {
  std::map<int, std::vector<int>> at;  // Vertex -> its edges of `edges`.
  auto ends = [&](int e) {
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    return std::array<int, 2>{mesh.from_vertex_handle(h).idx(),
                              mesh.to_vertex_handle(h).idx()};
  };
  for (int e : edges) {
    for (int v : ends(e)) at[v].push_back(e);
  }
  std::vector<std::vector<int>> pieces;
  std::map<int, bool> seen;
  for (int start : edges) {
    if (seen[start]) continue;
    std::vector<int> piece, stack = {start};
    seen[start] = true;
    while (!stack.empty()) {
      const int e = stack.back();
      stack.pop_back();
      piece.push_back(e);
      for (int v : ends(e)) {
        for (int f : at[v]) {
          if (!seen[f]) seen[f] = true, stack.push_back(f);
        }
      }
    }
    pieces.push_back(piece);
  }
  return pieces;
}

// tests/data/cad_holdout5's Delaunay grooved sleeve: rings of 8-degree
// facet folds (16 chords of a circle of radius 17) where no B-rep edge is.
// Each chord's line goes on into the next chord, out of its plane by the
// polygon's turn (22.5 degrees, more than the fold): judged alone,
// cornered_folds takes both its ends for corners and leaves it unjudged;
// judged in the piece of smooth folds it belongs to, the next chord is the
// line going on, and the piece folds smoothly as without the rule.
TEST(SmoothFoldsTest, ARingOfFacetFoldsIsNoCorneredLine) {
  const TruthMesh t = ReadTruthMesh("/cad_holdout5/grooved_sleeve_delaunay");
  const MeshMeasures m = *ComputeMeasures(t.mesh, {});
  std::vector<int> folds;
  for (TriMesh::EdgeHandle e : t.mesh.edges()) {
    const double deg = m.face_angle[e.idx()] / kRadPerDeg;
    if (t.sharp[e.idx()] || deg < 5 || deg >= 20) continue;
    if (FoldsSmoothly(t.mesh, m, e.idx(), kThetaU, false)) {
      folds.push_back(e.idx());
    }
  }
  // The rings: pieces of eight chords or more that cornered_folds leaves
  // unjudged edge by edge.
  int rings = 0;
  for (const std::vector<int>& piece : Pieces(t.mesh, folds)) {
    int alone = 0;
    for (int e : piece) alone += FoldsSmoothly(t.mesh, m, e, kThetaU, true);
    if (piece.size() < 8 || alone > 0) continue;
    ++rings;
    EXPECT_TRUE(SmoothFoldAlong(t.mesh, m, piece, kThetaU, true))
        << piece.size();
  }
  EXPECT_GE(rings, 3);
}

TEST(SmoothFoldsTest, ACreaseAmongFoldingFacetsIsNoSmoothFold) {
  for (double crease_deg : {12.0, 20.0, 30.0, 38.0}) {
    const TriMesh mesh = ToTriMesh(Roof(std::tan(DegToRad(crease_deg) / 2)));
    const MeshMeasures m = *ComputeMeasures(mesh, {});
    const std::vector<int> ridge = RidgeEdges(mesh);
    ASSERT_EQ(ridge.size(), 10u);
    int smooth = 0;
    for (int e : ridge) smooth += FoldsSmoothly(mesh, m, e, kThetaU, true);
    EXPECT_EQ(smooth, 0) << crease_deg;
    EXPECT_FALSE(SmoothFoldAlong(mesh, m, ridge, kThetaU, true)) << crease_deg;
  }
}

TEST(SmoothFoldsTest, AnEmptyPieceIsNoSmoothFold) {
  const TriMesh mesh = ToTriMesh(Roof(0));
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  EXPECT_FALSE(SmoothFoldAlong(mesh, m, {}, kThetaU, true));
}

}  // namespace
}  // namespace ridgeline
