// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/hub_index.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/angles.h"
#include "core/curve_growing.h"
#include "core/edge_strength.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// A fan of `spokes` (even) triangles round a hub at the origin, its rim on
// the unit circle going up and down by `height` (with `varied`, scaled by
// 1 + i % 7 / 10, so that spokes differ in strength): every spoke is a
// ridge or a valley that ends at the hub, and the rim is the boundary.
MeshArrays Fan(int spokes, double height, bool varied) {
  MeshArrays m;
  m.positions.push_back({0, 0, 0});
  for (int i = 0; i < spokes; ++i) {
    const double t = 2 * M_PI * i / spokes;
    const double z =
        (i % 2 == 0 ? height : -height) * (varied ? 1 + (i % 7) / 10.0 : 1.0);
    m.positions.push_back({std::cos(t), std::sin(t), z});
  }
  for (int i = 0; i < spokes; ++i) {
    m.triangles.push_back({0, static_cast<uint32_t>(1 + i),
                           static_cast<uint32_t>(1 + (i + 1) % spokes)});
  }
  return m;
}

TEST(HubIndexTest, AnswersAsTheScanDoes) {
  const TriMesh mesh = ToTriMesh(Fan(400, 0.05, true));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  ASSERT_TRUE(HubIndex::IsHub(mesh, TriMesh::VertexHandle(0)));
  HubIndex hubs(mesh, m.face_angle);
  for (const UrlThresholds& t :
       {UrlThresholds{40 * kRadPerDeg, 5 * kRadPerDeg, 4},
        UrlThresholds{181 * kRadPerDeg, 1 * kRadPerDeg, 1},
        UrlThresholds{181 * kRadPerDeg, 1 * kRadPerDeg, 1.001}}) {
    for (auto h : mesh.vih_range(TriMesh::VertexHandle(0))) {
      auto any = [](int) { return true; };
      const auto scan = UrlStrongestEdge(mesh, m.face_angle, t, h, any);
      const auto indexed =
          UrlStrongestEdge(mesh, m.face_angle, t, h, any, &hubs);
      ASSERT_EQ(scan.has_value(), indexed.has_value()) << h.idx();
      if (!scan.has_value()) continue;
      EXPECT_EQ(scan->leaving, indexed->leaving) << h.idx();
      EXPECT_EQ(scan->relaxed, indexed->relaxed) << h.idx();
    }
  }
}

TEST(HubIndexTest, TwentyThousandSpokesCostAboutLinearWork) {
  // Each spoke is a seed whose curve arrives at the hub. A scan there looks
  // at all 20k edges for each of the 20k curves (4e8); the index builds
  // once and then looks at a few tree nodes per curve.
  constexpr int kSpokes = 20000;
  const TriMesh mesh = ToTriMesh(Fan(kSpokes, 0.05, false));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const UrlThresholds t{40 * kRadPerDeg, 5 * kRadPerDeg, 4};
  HubIndex hubs(mesh, m.face_angle);
  std::vector<uint8_t> visited(mesh.n_edges(), 0);
  int grown = 0;
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(0))) {
    const int e = mesh.edge_handle(h).idx();
    ASSERT_GE(m.face_angle[e], t.upper_rad);
    if (visited[e]) continue;
    GrowCurve(
        mesh, m.face_angle, [&](int) { return t; }, e, visited,
        [](int) { return false; }, &hubs);
    ++grown;
  }
  EXPECT_GT(grown, kSpokes / 2);
  EXPECT_LT(hubs.evaluations(), int64_t{200} * kSpokes);
}

}  // namespace
}  // namespace ridgeline
