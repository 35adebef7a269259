// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/corner_stops.h"

#include <algorithm>
#include <set>
#include <string>
#include <utility>

#include "core/angles.h"
#include "core/curve_growing.h"
#include "core/detect.h"
#include "core/mesh_file_reader.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr double kUpper = 40 * kRadPerDeg;

// A flat octagonal fan: the centre 0 and rim vertices 1-8, so the spoke
// from 1 arrives at the centre, the spoke to 5 goes straight on and those
// to 3 and 7 leave at right angles. The crease angles are set by hand:
// only they matter to the rule.
struct Fan {
  TriMesh mesh = ToTriMesh(DiskMesh(8));
  std::vector<double> crease = std::vector<double>(mesh.n_edges(), 0);
  int Spoke(int rim) const { return EdgeBetween(mesh, 0, rim); }
  void Set(int rim, double deg) { crease[Spoke(rim)] = deg * kRadPerDeg; }
  bool Stops() const {
    const auto arriving =
        mesh.find_halfedge(TriMesh::VertexHandle(1), TriMesh::VertexHandle(0));
    const auto leaving =
        mesh.find_halfedge(TriMesh::VertexHandle(0), TriMesh::VertexHandle(5));
    return StopsAtCorner(mesh, crease, kUpper, arriving, leaving);
  }
};

TEST(CornerStopsTest, AWeakStepOutOfACornerOfCreasesIsRefused) {
  Fan fan;
  fan.Set(1, 80);             // The curve's crease.
  fan.Set(5, 7);              // A facet line straight on.
  EXPECT_FALSE(fan.Stops());  // No other crease: no corner.
  fan.Set(3, 90);             // A second crease meets it: a corner.
  EXPECT_TRUE(fan.Stops());
  fan.Set(5, 40);  // A step of theta_u is a crease of its own.
  EXPECT_FALSE(fan.Stops());
  fan.Set(5, 7);
  fan.Set(1, 39);  // Arriving along a shallow edge: not judged.
  EXPECT_FALSE(fan.Stops());
}

TEST(CornerStopsTest, GrowingEndsAtTheCorner) {
  Fan fan;
  fan.Set(1, 80);
  fan.Set(3, 90);
  fan.Set(5, 7);
  const int seed = fan.Spoke(1);
  for (const bool stops : {false, true}) {
    std::vector<uint8_t> visited(fan.mesh.n_edges(), 0);
    visited[fan.Spoke(3)] = 1;  // That crease grew first (it is sharper).
    const UrlThresholds face{kUpper, 5 * kRadPerDeg, 4};
    const GrownCurve c = GrowCurve(
        fan.mesh, fan.crease, [&](int) { return face; }, seed, visited,
        [](int) { return false; }, nullptr, nullptr, nullptr, stops);
    // Without the rule the 7-degree spoke is r-theta strong: the paper
    // weighs a candidate by |cos| of its turn, and the 90-degree crease
    // leaves at a right angle, so it weighs nothing.
    const bool has_spur = std::find(c.edges.begin(), c.edges.end(),
                                    fan.Spoke(5)) != c.edges.end();
    EXPECT_EQ(has_spur, !stops);
  }
}

std::set<std::pair<uint32_t, uint32_t>> Edges(const MeshArrays& mesh,
                                              bool corner_stops) {
  DetectOptions options;
  options.rules.corner_stops = corner_stops;
  const DetectionResult r = DetectFeatures(mesh, options).value();
  std::set<std::pair<uint32_t, uint32_t>> out;
  for (const FeatureEdge& e : r.edges) {
    out.insert({std::min(e.v0, e.v1), std::max(e.v0, e.v1)});
  }
  return out;
}

// The coarse slotted nut (FreeCAD's export dialog, 0.1 mm / 30 degrees)
// of tests/data/turned_chamfers: each slot's wall lines grew on past the
// slot floor's corners into a 6.6-7.3 degree facet line of the bore or the
// outer cylinder, one edge down to the bottom rim chamfer's line. With the
// rule those six edges are gone and nothing else changes, whole and split
// 1-to-4 (split, each facet line is two halves through a line point).
TEST(CornerStopsTest, SlottedNutLosesItsSlotCornerFacetLines) {
  const auto nut = ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) +
                                "/turned_chamfers/slotted_nut_30x4_dialog.stl");
  ASSERT_TRUE(nut.ok()) << nut.status();
  const MeshArrays split = MidpointSubdivide(*nut).mesh;
  for (const MeshArrays* mesh : {&*nut, &split}) {
    const auto on = Edges(*mesh, true);
    const auto off = Edges(*mesh, false);
    EXPECT_TRUE(std::includes(off.begin(), off.end(), on.begin(), on.end()));
    const size_t per_line = mesh == &split ? 2 : 1;
    EXPECT_EQ(off.size() - on.size(), 6 * per_line);
    for (const auto& [a, b] : off) {
      if (on.count({a, b})) continue;
      // Each lost edge is a near-vertical facet line (the nut's axis is z).
      const auto& pa = mesh->positions[a];
      const auto& pb = mesh->positions[b];
      EXPECT_GT(std::abs(pa[2] - pb[2]), 2.5);
    }
  }
}

}  // namespace
}  // namespace ridgeline
