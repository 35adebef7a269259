// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/curve_growing.h"

#include <array>
#include <cmath>
#include <set>
#include <vector>

#include "core/angles.h"
#include "core/geometric_order.h"
#include "core/measures.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

// The seeds' midpoints (summed ends) in seed order.
std::vector<std::array<double, 3>> SeedMidpoints(const MeshArrays& arrays) {
  const TriMesh mesh = ToTriMesh(arrays);
  const auto m = ComputeMeasures(mesh, {});
  std::vector<std::array<double, 3>> out;
  if (!m.ok()) return out;
  for (int e : SortedSeeds(mesh, m->face_angle, kFace.upper_rad)) {
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const auto s = mesh.point(mesh.from_vertex_handle(h)) +
                   mesh.point(mesh.to_vertex_handle(h));
    out.push_back({s[0], s[1], s[2]});
  }
  return out;
}

TEST(SortedSeedsTest, LargestFirstTiesByGeometryNotIndex) {
  // A cube's 36 rim edges all bend 90 degrees: every pair is a tie. The
  // same cube with its vertices and faces numbered backwards gives the
  // seeds in the same places, in the same order.
  const MeshArrays cube = CubeMesh(3);
  MeshArrays reversed = cube;
  const uint32_t n = static_cast<uint32_t>(cube.positions.size());
  for (uint32_t v = 0; v < n; ++v) {
    reversed.positions[n - 1 - v] = cube.positions[v];
  }
  reversed.triangles.assign(cube.triangles.rbegin(), cube.triangles.rend());
  for (auto& t : reversed.triangles) {
    for (uint32_t& v : t) v = n - 1 - v;
  }
  const auto a = SeedMidpoints(cube);
  ASSERT_EQ(a.size(), 36u);
  EXPECT_EQ(a, SeedMidpoints(reversed));
  // Largest first, whatever the order among ties.
  const TriMesh mesh = ToTriMesh(cube);
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  const std::vector<int> seeds = SortedSeeds(mesh, m->face_angle, 0.1);
  for (size_t i = 1; i < seeds.size(); ++i) {
    EXPECT_GE(m->face_angle[seeds[i - 1]], m->face_angle[seeds[i]]);
  }
  // Sorted by keys made once, in EdgeBeforeByGeometry's order among ties.
  const std::vector<int> rim = SortedSeeds(mesh, m->face_angle, 1.5);
  ASSERT_EQ(rim.size(), 36u);
  for (size_t i = 1; i < rim.size(); ++i) {
    EXPECT_TRUE(EdgeBeforeByGeometry(mesh, rim[i - 1], rim[i])) << i;
  }
}

TEST(GrowCurveTest, FollowsACreaseFromEndToEnd) {
  // z = 0.7 |x|: a 70-degree crease along x = 0 across the whole grid.
  const int n = 8;
  const TriMesh mesh = ToTriMesh(
      HeightFieldMesh([](double x, double) { return 0.7 * std::fabs(x); }, n));
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  std::vector<int> crease;
  for (int e : SortedSeeds(mesh, m->face_angle, kFace.upper_rad)) {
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
  const std::vector<int> seeds =
      SortedSeeds(mesh, m->face_angle, kFace.upper_rad);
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
