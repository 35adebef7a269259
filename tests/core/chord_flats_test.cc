// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/chord_flats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/angles.h"
#include "core/detect.h"
#include "core/measures.h"
#include "core/mesh_file_reader.h"
#include "gtest/gtest.h"
#include "tests/fixtures/feature_truth.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/kernel_meshes.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr double kUpper = 40 * kRadPerDeg;
constexpr double kRadius = 10;
constexpr double kHeight = 10;

// A cylinder of kRadius along z, cut into facets of `step_deg` round its
// axis, with a flat from angle -flat_deg to +flat_deg (a chord of it, every
// vertex on the cylinder; none when flat_deg is 0), kHeight long, capped
// (PrismMesh). Profile vertex 0 is at +flat_deg, the last at -flat_deg:
// the flat's lines run from vertex 0 and from vertex n - 1 up.
struct FlattedCylinder {
  std::vector<std::array<double, 2>> profile;
  MeshArrays arrays;

  FlattedCylinder(double flat_deg, double step_deg) {
    const double from = flat_deg * kRadPerDeg;
    const int n =
        static_cast<int>(std::lround((360 - 2 * flat_deg) / step_deg)) +
        (flat_deg > 0);
    const double span = 2 * M_PI - 2 * from;
    for (int i = 0; i < n; ++i) {
      const double phi = from + span * i / (flat_deg > 0 ? n - 1 : n);
      profile.push_back({kRadius * std::cos(phi), kRadius * std::sin(phi)});
    }
    arrays = PrismMesh(profile, kHeight);
  }
  int k() const { return static_cast<int>(profile.size()); }
  // The side line up from profile vertex i.
  int Line(const TriMesh& mesh, int i) const {
    return EdgeBetween(mesh, i, k() + i);
  }
};

std::vector<int> Flats(const TriMesh& mesh,
                       const std::vector<uint8_t>* noisy = nullptr,
                       bool holed = true) {
  const auto m = ComputeMeasures(mesh, {});
  EXPECT_TRUE(m.ok()) << m.status();
  return ChordFlatEdges(mesh, *m, m->face_angle, kUpper, noisy, {}, holed);
}

TEST(ChordFlatsTest, AWrenchFlatsTwoLinesAreTaken) {
  // A dead centre's body: r 10 cut into 4.3-degree facets, a flat 1 deep
  // (at x = 9: +-25.8 degrees round the axis), whose lines fold 28 degrees.
  const FlattedCylinder c(25.84, 4.3);
  const TriMesh mesh = ToTriMesh(c.arrays);
  std::vector<int> lines = {c.Line(mesh, 0), c.Line(mesh, c.k() - 1)};
  std::sort(lines.begin(), lines.end());
  EXPECT_GT(RadToDeg(ComputeMeasures(mesh, {})->face_angle[lines[0]]), 27);
  EXPECT_EQ(Flats(mesh), lines);
  // Not on noisy ground.
  std::vector<uint8_t> noisy(mesh.n_edges(), 0);
  for (int e : lines) noisy[e] = 1;
  EXPECT_TRUE(Flats(mesh, &noisy).empty());
}

TEST(ChordFlatsTest, AFlatSplitOneToFourKeepsBothLines) {
  const FlattedCylinder c(25.84, 4.3);
  const SubdividedMesh split = MidpointSubdivide(c.arrays);
  const TriMesh mesh = ToTriMesh(split.mesh);
  std::vector<int> halves;
  for (int i : {0, c.k() - 1}) {
    const uint32_t mid = split.midpoint.at(
        VertexPair(static_cast<uint32_t>(i), static_cast<uint32_t>(c.k() + i)));
    halves.push_back(EdgeBetween(mesh, i, static_cast<int>(mid)));
    halves.push_back(EdgeBetween(mesh, static_cast<int>(mid), c.k() + i));
  }
  std::sort(halves.begin(), halves.end());
  EXPECT_EQ(Flats(mesh), halves);
}

TEST(ChordFlatsTest, CylindersFacetsStayFacets) {
  // Cut alike, a coarse cylinder's lines fold alike: no flat (12, 22.5 and
  // 30 degrees a facet; the flat's test would read ratio 1).
  for (double step : {4.3, 12.0, 22.5, 30.0}) {
    const FlattedCylinder c(0, step);
    EXPECT_TRUE(Flats(ToTriMesh(c.arrays)).empty()) << step;
  }
  // One facet four steps wide among the others (its lines fold 2.5 steps)
  // is taken; three steps wide (2 steps) is a cylinder cut unevenly.
  EXPECT_EQ(Flats(ToTriMesh(FlattedCylinder(2 * 4.3, 4.3).arrays)).size(), 2u);
  EXPECT_TRUE(Flats(ToTriMesh(FlattedCylinder(1.5 * 4.3, 4.3).arrays)).empty());
}

TEST(ChordFlatsTest, AFlatOnAConeIsNoChordFlat) {
  // The same flat on a cone (its top ring shrunk to 0.8: the facets tilt
  // 11 degrees off the lines): beyond each line lies no cylinder about an
  // axis along it.
  FlattedCylinder c(25.84, 4.3);
  for (auto& p : c.arrays.positions) {
    if (p[2] == kHeight) p[0] *= 0.8, p[1] *= 0.8;
  }
  EXPECT_TRUE(Flats(ToTriMesh(c.arrays)).empty());
}

// tests/data/cad_holdout13's hex standoff (chordal export): its six flats
// meet the turned corners in twelve 24.6-degree lines, one mesh edge each.
// A cross hole runs through two flats, and the walk across each of those
// meets the hole's 90-degree rim before the flat's other line: only with
// holed_flats are their four lines taken, each on its own side's facets.
TEST(ChordFlatsTest, AFlatWithAHoleKeepsItsLines) {
  const std::string stem = std::string(RIDGELINE_TEST_DATA_DIR) +
                           "/cad_holdout13/hex_standoff_chordal";
  const auto arrays = ReadMeshFile(stem + ".stl");
  ASSERT_TRUE(arrays.ok()) << arrays.status();
  const auto truth = ReadKernelTruth(stem + ".truth", *arrays);
  ASSERT_TRUE(truth.ok()) << truth.status();
  const TriMesh mesh = ToTriMesh(*arrays);
  auto all_true = [&](const std::vector<int>& lines) {
    for (int e : lines) {
      const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
      const VertexPair p = MakePair(mesh.from_vertex_handle(h).idx(),
                                    mesh.to_vertex_handle(h).idx());
      if (truth->edges.count(p) == 0) return false;
    }
    return true;
  };
  const std::vector<int> whole = Flats(mesh, nullptr, false);
  const std::vector<int> holed = Flats(mesh, nullptr, true);
  EXPECT_EQ(whole.size(), 8u);
  EXPECT_EQ(holed.size(), 12u);
  EXPECT_TRUE(
      std::includes(holed.begin(), holed.end(), whole.begin(), whole.end()));
  EXPECT_TRUE(all_true(holed));
  // The cylinders' own facets stay facets with the rule.
  for (double step : {4.3, 12.0, 22.5, 30.0}) {
    EXPECT_TRUE(Flats(ToTriMesh(FlattedCylinder(0, step).arrays)).empty())
        << step;
  }
}

TEST(ChordFlatsTest, DetectionKeepsTheLinesOnlyWithTheRule) {
  // The flat runs out through both caps, whose rims turn by 28 degrees at
  // its corners: each line, one edge, would be a rung (core/falseness.h)
  // but for the rule.
  const FlattedCylinder c(25.84, 4.3);
  const auto has_line = [&](const DetectOptions& options) {
    const auto result = DetectFeatures(c.arrays, options);
    EXPECT_TRUE(result.ok()) << result.status();
    int found = 0;
    for (const FeatureEdge& e : result->edges) {
      for (uint32_t i : {0u, static_cast<uint32_t>(c.k() - 1)}) {
        found += e.v0 == i && e.v1 == c.k() + i;
      }
    }
    return found;
  };
  DetectOptions on;
  EXPECT_EQ(has_line(on), 2);
  DetectOptions off;
  off.rules.chord_flats = false;
  EXPECT_EQ(has_line(off), 0);
}

}  // namespace
}  // namespace ridgeline
