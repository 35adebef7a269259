// MatchFeatures on the real meshes of tests/data: each against itself, and
// an ABC model against another CAD system's export of it.
#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

#include "core/detect.h"
#include "core/feature_matching.h"
#include "core/mesh_file_reader.h"
#include "core/vec3.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

// Invariant on real meshes: a mesh matched with itself pairs every feature
// with itself, at distance 0, including overlapping curves (crank.off's
// split non-manifold edges put one edge in two curves).
TEST(FeatureMatchingTest, EveryRealMeshMatchesItselfCompletely) {
  const std::string data = RIDGELINE_TEST_DATA_DIR;
  for (const char* name :
       {"fandisk.off", "crank.off", "block.off", "casting.off",
        "rocker-arm.off", "abc_00007974_5.obj", "plane_holes.obj",
        "1002_tray_bottom.stl", "featuretype.stl"}) {
    SCOPED_TRACE(name);
    auto mesh = ReadMeshFile(data + "/" + name);
    ASSERT_TRUE(mesh.ok()) << mesh.status();
    auto d = DetectFeatures(*mesh, DetectOptions{});
    ASSERT_TRUE(d.ok()) << d.status();
    auto r = MatchFeatures(*mesh, *d, *mesh, *d, MatchOptions{});
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_THAT(r->a.unmatched_corners, ::testing::IsEmpty());
    EXPECT_THAT(r->a.unmatched_curves, ::testing::IsEmpty());
    EXPECT_THAT(r->b.unmatched_curves, ::testing::IsEmpty());
    EXPECT_EQ(r->corners.size(), d->corners.size());
    ASSERT_EQ(r->curves.size(), d->curves.size());
    for (const MatchedCorner& c : r->corners) {
      EXPECT_EQ(c.vertex_a, c.vertex_b);
      EXPECT_EQ(c.distance, 0);
    }
    for (const MatchedCurve& c : r->curves) {
      EXPECT_EQ(r->a.curves[c.curve_a].vertices,
                r->b.curves[c.curve_b].vertices);
      // Zero but for double rounding (coordinates are read as the decimal
      // text's nearest doubles, not float-exact).
      EXPECT_LE(c.distance, 1e-12 * c.length_a);
      for (const CurvePoint& p : c.a_on_b)
        EXPECT_LT(p.distance, 1e-9 * c.length_a);
    }
  }
}

// The ABC model 00000006 as NH-Rep's OBJ and as Onshape's STL export (in
// metres, another tessellation): scale the STL by 1000 and match.
TEST(FeatureMatchingTest, AbcModelAgainstItsOnshapeExport) {
  const std::string data = RIDGELINE_TEST_DATA_DIR;
  auto obj = ReadMeshFile(data + "/abc_00000006.obj");
  auto stl = ReadMeshFile(data + "/abc_00000006_onshape_meters.stl");
  ASSERT_TRUE(obj.ok()) << obj.status();
  ASSERT_TRUE(stl.ok()) << stl.status();
  for (auto& p : stl->positions) {
    for (double& x : p) x *= 1000;
  }
  auto da = DetectFeatures(*obj, DetectOptions{});
  auto db = DetectFeatures(*stl, DetectOptions{});
  ASSERT_TRUE(da.ok() && db.ok());
  auto r = MatchFeatures(*obj, *da, *stl, *db, MatchOptions{});
  ASSERT_TRUE(r.ok()) << r.status();
  const MatchResult& m = *r;
  std::printf(
      "abc_00000006: obj %zu corners %zu curves, stl %zu corners %zu curves;"
      " matched %zu corners, %zu curves; removed curves obj %zu stl %zu;"
      " unmatched corners obj %zu stl %zu\n",
      da->corners.size(), da->curves.size(), db->corners.size(),
      db->curves.size(), m.corners.size(), m.curves.size(),
      m.a.unmatched_curves.size(), m.b.unmatched_curves.size(),
      m.a.unmatched_corners.size(), m.b.unmatched_corners.size());
  for (const auto* side : {&m.a, &m.b}) {
    for (const UnmatchedCurve& u : side->unmatched_curves) {
      std::printf("  %s curve of %zu vertices: %s%s\n",
                  side == &m.a ? "obj" : "stl", u.curve.vertices.size(),
                  UnmatchedReasonName(u.reason), u.removed ? " (removed)" : "");
    }
  }
  // Robust under detector tuning: nearly everything pairs up (today: all
  // 18 corners and all 32 curves of each, nothing removed), and every
  // correspondence lands within the longer mesh's longest feature edge.
  EXPECT_GE(m.corners.size(), 0.9 * da->corners.size());
  EXPECT_GE(m.corners.size(), 0.9 * db->corners.size());
  EXPECT_GE(m.curves.size(), 0.9 * da->curves.size());
  EXPECT_GE(m.curves.size(), 0.9 * db->curves.size());
  double h = 0;
  for (const auto& [mesh, d] :
       {std::pair{&*obj, &*da}, std::pair{&*stl, &*db}}) {
    for (const FeatureEdge& e : d->edges) {
      h = std::max(h, Distance(mesh->positions[e.v0], mesh->positions[e.v1]));
    }
  }
  double worst = 0;
  for (const MatchedCurve& c : m.curves) {
    for (const CurvePoint& p : c.a_on_b) worst = std::max(worst, p.distance);
    for (const CurvePoint& p : c.b_on_a) worst = std::max(worst, p.distance);
    EXPECT_NEAR(c.length_a, c.length_b,
                0.05 * std::max(c.length_a, c.length_b) + h);
  }
  for (const MatchedCorner& c : m.corners) EXPECT_LT(c.distance, 1e-3 * h);
  std::printf("  worst correspondence %.4g, longest feature edge %.4g\n", worst,
              h);
  EXPECT_LE(worst, h);
}

}  // namespace
}  // namespace ridgeline
