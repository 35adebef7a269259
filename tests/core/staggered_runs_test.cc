// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/staggered_runs.h"

#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "core/detect.h"
#include "core/mesh_file_reader.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// Edge e from (0, 0) to (2, 0) and edge g from (g0, 1) to (g0 + 2, 1), the
// two long sides of one flat strip of two triangles: the fraction of the
// shorter projection on e's line that the two share.
double StripFraction(double g0) {
  MeshArrays m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {g0, 1, 0}, {g0 + 2, 1, 0}};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  const TriMesh mesh = ToTriMesh(m);
  const std::vector<double> flat(mesh.n_edges(), 0);
  return BesideFraction(mesh, flat, EdgeBetween(mesh, 0, 1),
                        EdgeBetween(mesh, 2, 3));
}

TEST(StaggeredRunsTest, BesideFractionIsTheSharedShareOfTheShorterLine) {
  EXPECT_NEAR(StripFraction(0), 1.0, 1e-12);
  EXPECT_NEAR(StripFraction(1), 0.5, 1e-12);
  EXPECT_NEAR(StripFraction(-1), 0.5, 1e-12);
  EXPECT_NEAR(StripFraction(2.5), 0.0, 1e-12);
}

TEST(StaggeredRunsTest, LiesBesideFromHalfTheShorterLine) {
  MeshArrays m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0.9, 1, 0}, {2.9, 1, 0}};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  const TriMesh near = ToTriMesh(m);
  const std::vector<double> flat(near.n_edges(), 0);
  EXPECT_TRUE(LiesBeside(near, flat, EdgeBetween(near, 0, 1),
                         EdgeBetween(near, 2, 3)));  // 0.55
  m.positions[2][0] = 1.1;
  m.positions[3][0] = 3.1;
  const TriMesh far = ToTriMesh(m);
  EXPECT_FALSE(LiesBeside(far, flat, EdgeBetween(far, 0, 1),
                          EdgeBetween(far, 2, 3)));  // 0.45
}

// The holdout pulley's coarse mesh (FreeCAD at 1 rad): the 71-degree rims
// where the belt groove meets the rims' tops (x = 6 and 14, radius 30), 14
// edges each, beside a 0.8 mm chamfer meshed with 13 and 14 vertices whose
// diagonals fold 44-61 degrees. Read as a smooth run's middles, the
// diagonals flattened 3 of each rim's edges and the rest were dropped short.
std::set<std::pair<int, int>> RimEdges(const MeshArrays& mesh) {
  std::set<std::pair<int, int>> rim;
  const TriMesh m = ToTriMesh(mesh);
  for (auto e : m.edges()) {
    const auto p = m.point(e.v0()), q = m.point(e.v1());
    auto on_rim = [](const OpenMesh::Vec3d& v) {
      return (std::fabs(v[0] - 6) < 1e-3 || std::fabs(v[0] - 14) < 1e-3) &&
             std::fabs(std::hypot(v[1], v[2]) - 30) < 1e-3;
    };
    if (on_rim(p) && on_rim(q) && std::fabs(p[0] - q[0]) < 1e-3) {
      rim.insert({e.v0().idx(), e.v1().idx()});
    }
  }
  return rim;
}

int RimEdgesFound(const MeshArrays& mesh, bool rule) {
  const std::set<std::pair<int, int>> rim = RimEdges(mesh);
  DetectOptions options;
  options.rules.staggered_runs = rule;
  const auto result = DetectFeatures(mesh, options);
  EXPECT_TRUE(result.ok()) << result.status();
  if (!result.ok()) return -1;
  int found = 0;
  for (const auto& e : result->edges) {
    found += rim.count({e.v0, e.v1}) + rim.count({e.v1, e.v0});
  }
  return found;
}

TEST(StaggeredRunsTest, CoarsePulleyRimsAreWholeNotFlattenedByChamferZigZags) {
  const auto mesh = ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) +
                                 "/cad_holdout/pulley_coarse.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  ASSERT_EQ(RimEdges(*mesh).size(), 28u);
  EXPECT_EQ(RimEdgesFound(*mesh, true), 28);
  EXPECT_LT(RimEdgesFound(*mesh, false), 28);
}

TEST(StaggeredRunsTest, CoarseCylinderLinesStillSmoothSplitOrNot) {
  // A six-facet cylinder's lines lie side by side and stay flat.
  const MeshArrays prism = PrismMesh(RegularPolygon(6), 2.0);
  for (const MeshArrays& m : {prism, MidpointSubdivide(prism).mesh}) {
    const auto result = DetectFeatures(m, DetectOptions{});
    ASSERT_TRUE(result.ok()) << result.status();
    const TriMesh mesh = ToTriMesh(m);
    for (const auto& e : result->edges) {
      const auto p = mesh.point(TriMesh::VertexHandle(e.v0));
      const auto q = mesh.point(TriMesh::VertexHandle(e.v1));
      EXPECT_LT(std::fabs(p[2] - q[2]), 1e-12)
          << "a vertical facet line is a feature";
    }
  }
}

}  // namespace
}  // namespace ridgeline
