// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/curve_growing.h"

#include <cmath>
#include <set>

#include "core/angles.h"
#include "core/measures.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

TEST(SortedSeedsTest, LargestFirstTiesBySmallerIndex) {
  EXPECT_THAT(SortedSeeds({0.5, 1.0, 0.5, 0.1, 0.3}, 0.3),
              ElementsAre(1, 0, 2, 4));
}

TEST(GrowCurveTest, FollowsACreaseFromEndToEnd) {
  // z = 0.7 |x|: a 70-degree crease along x = 0 across the whole grid.
  const int n = 8;
  const TriMesh mesh = ToTriMesh(
      HeightFieldMesh([](double x, double) { return 0.7 * std::fabs(x); }, n));
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  std::vector<int> crease;
  for (int e : SortedSeeds(m->face_angle, kFace.upper_rad)) {
    if (m->face_angle[e] < M_PI) crease.push_back(e);  // Not the rim.
  }
  ASSERT_EQ(crease.size(), static_cast<size_t>(n));
  std::vector<uint8_t> visited(mesh.n_edges(), 0);
  const GrownCurve c = GrowCurve(mesh, m->face_angle, kFace, crease[0], visited,
                                 [](int) { return false; });
  // The crease, then on along the rim: both rim directions at the crease's
  // ends are 180-degree boundary edges, url-strongest by face angle.
  std::set<int> got(c.edges.begin(), c.edges.end());
  for (int e : crease) EXPECT_TRUE(got.count(e)) << e;
  EXPECT_EQ(c.vertices.size(), c.edges.size() + 1);
  for (int e : c.edges) EXPECT_TRUE(visited[e]);
  int marked = 0;
  for (uint8_t v : visited) marked += v;
  EXPECT_EQ(marked, static_cast<int>(c.edges.size()));
  // Consecutive edges share the listed vertex.
  for (size_t i = 0; i < c.edges.size(); ++i) {
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(c.edges[i]), 0);
    const std::set<int> ends = {mesh.from_vertex_handle(h).idx(),
                                mesh.to_vertex_handle(h).idx()};
    EXPECT_EQ(ends, (std::set<int>{c.vertices[i], c.vertices[i + 1]}));
  }
}

TEST(GrowCurveTest, StopsAtVisitedEdgesAndClosesLoops) {
  const TriMesh mesh = ToTriMesh(CubeMesh(3));
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  const std::vector<int> seeds = SortedSeeds(m->face_angle, kFace.upper_rad);
  ASSERT_EQ(seeds.size(), 36u);
  std::vector<uint8_t> visited(mesh.n_edges(), 0);
  size_t covered = 0;
  int curves = 0;
  for (int s : seeds) {
    if (visited[s]) continue;
    const GrownCurve c = GrowCurve(mesh, m->face_angle, kFace, s, visited,
                                   [](int) { return false; });
    ++curves;
    covered += c.edges.size();
    for (int e : c.edges) EXPECT_NEAR(m->face_angle[e], M_PI / 2, 1e-12);
    if (c.closed) {
      EXPECT_EQ(c.vertices.front(), c.vertices.back());
    }
  }
  // Every ridge edge is taken exactly once, by fewer curves than ridges.
  EXPECT_EQ(covered, 36u);
  EXPECT_LT(curves, 12);
}

TEST(GrowCurveTest, RelaxedStepBridgesAGapToAKnownFeature) {
  // A 70-degree crease with one edge faded to 8 degrees and rivals of 4
  // degrees round its lower end: the faded edge dominates (w = 8 against at
  // most 2.8) but not by r = 4, so only the relaxed step may take it, and
  // only when its far end is known or strong.
  const int n = 8;
  const TriMesh mesh = ToTriMesh(
      HeightFieldMesh([](double x, double) { return 0.7 * std::fabs(x); }, n));
  auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  std::vector<double> angle = m->face_angle;
  // Weaken the crease edge at y in [0, 0.25] and give every edge at its
  // lower end a rival weighted angle, so no candidate is 4x the others.
  const int mid = n / 2;  // Grid column of x = 0.
  auto vid = [&](int i, int j) { return j * (n + 1) + i; };
  const int weak = EdgeBetween(mesh, vid(mid, 4), vid(mid, 5));
  ASSERT_GE(weak, 0);
  angle[weak] = 8 * kRadPerDeg;
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(vid(mid, 4)))) {
    const int e = mesh.edge_handle(h).idx();
    if (e != weak && angle[e] < 1e-9) angle[e] = 4 * kRadPerDeg;
  }
  const int start = EdgeBetween(mesh, vid(mid, 3), vid(mid, 4));
  std::vector<uint8_t> visited(mesh.n_edges(), 0);
  const GrownCurve strict =
      GrowCurve(mesh, angle, kFace, start, visited, [](int) { return false; });
  EXPECT_EQ(std::count(strict.edges.begin(), strict.edges.end(), weak), 0);
  std::fill(visited.begin(), visited.end(), 0);
  const GrownCurve relaxed =
      GrowCurve(mesh, angle, kFace, start, visited, [](int) { return true; });
  EXPECT_EQ(std::count(relaxed.edges.begin(), relaxed.edges.end(), weak), 1);
  EXPECT_GE(relaxed.relaxed_steps, 1);
}

}  // namespace
}  // namespace ridgeline
