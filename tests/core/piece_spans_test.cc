// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/piece_spans.h"

#include <cmath>
#include <cstdint>
#include <utility>

#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr int kN = 10;  // A 10 x 10 grid over [0, 10]^2: ids j * 11 + i.

int Id(int i, int j) { return j * (kN + 1) + i; }

// Two creases along the grid lines x = 5 and y = 5 that cross at (5, 5),
// between four planar quadrants: every other edge is flat.
MeshArrays CrossedCreases() {
  return HeightFieldMesh(
      [](double x, double y) {
        return 0.5 * std::fabs(x - 5) + 0.2 * std::fabs(y - 5);
      },
      kN, 0, 10, 0, 10);
}

// The piece along x = 5 from (5, j0) to (5, j1), through `ids` (the
// vertices in order).
Subcurve Along(const TriMesh& mesh, const std::vector<int>& ids) {
  Subcurve s;
  s.vertices = ids;
  for (size_t k = 0; k + 1 < ids.size(); ++k) {
    s.edges.push_back(EdgeBetween(mesh, ids[k], ids[k + 1]));
  }
  return s;
}

std::vector<int> Column(int j0, int j1) {
  std::vector<int> ids;
  for (int j = j0; j <= j1; ++j) ids.push_back(Id(5, j));
  return ids;
}

// The same column in the 1-to-4 split: each original edge's midpoint
// between its ends.
std::vector<int> SplitColumn(const SubdividedMesh& split, int j0, int j1) {
  std::vector<int> ids = {Id(5, j0)};
  for (int j = j0; j < j1; ++j) {
    const uint32_t a = Id(5, j), b = Id(5, j + 1);
    ids.push_back(static_cast<int>(split.midpoint.at({a, b})));
    ids.push_back(static_cast<int>(b));
  }
  return ids;
}

TEST(PieceSpansTest, LinePointsJoinSpansWholeAndSplit) {
  const MeshArrays arrays = CrossedCreases();
  const TriMesh whole = ToTriMesh(arrays);
  const MeshMeasures mw = *ComputeMeasures(whole, {});
  // Interior line points join; (5, 5), where four creases meet, does not.
  EXPECT_EQ(PieceSpans(whole, mw.face_angle, Along(whole, Column(1, 4))), 1);
  EXPECT_EQ(PieceSpans(whole, mw.face_angle, Along(whole, Column(2, 8))), 2);
  const SubdividedMesh split = MidpointSubdivide(arrays);
  const TriMesh halves = ToTriMesh(split.mesh);
  const MeshMeasures ms = *ComputeMeasures(halves, {});
  const Subcurve s = Along(halves, SplitColumn(split, 2, 8));
  EXPECT_EQ(s.edges.size(), 12u);
  EXPECT_EQ(PieceSpans(halves, ms.face_angle, s), 2);
}

// A piece that turns at every vertex, on a surface where every edge is
// bent, keeps one span per edge, and its halves count the same.
TEST(PieceSpansTest, TurningPieceCountsItsEdgesWholeAndSplit) {
  const MeshArrays arrays = HeightFieldMesh(
      [](double x, double y) { return 0.1 * (x * x + 3 * y * y + x * y); }, kN,
      0, 10, 0, 10);
  const TriMesh whole = ToTriMesh(arrays);
  const MeshMeasures mw = *ComputeMeasures(whole, {});
  const std::vector<int> ids = {Id(2, 2), Id(3, 2), Id(4, 3), Id(5, 3),
                                Id(6, 4)};
  EXPECT_EQ(PieceSpans(whole, mw.face_angle, Along(whole, ids)), 4);
  const SubdividedMesh split = MidpointSubdivide(arrays);
  const TriMesh halves = ToTriMesh(split.mesh);
  const MeshMeasures ms = *ComputeMeasures(halves, {});
  std::vector<int> split_ids = {ids[0]};
  for (size_t k = 0; k + 1 < ids.size(); ++k) {
    const uint32_t a = ids[k], b = ids[k + 1];
    const auto it = split.midpoint.find({std::min(a, b), std::max(a, b)});
    ASSERT_NE(it, split.midpoint.end());
    split_ids.push_back(static_cast<int>(it->second));
    split_ids.push_back(ids[k + 1]);
  }
  EXPECT_EQ(PieceSpans(halves, ms.face_angle, Along(halves, split_ids)), 4);
}

}  // namespace
}  // namespace ridgeline
