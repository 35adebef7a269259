// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/turn_corners.h"

#include <cmath>

#include "core/angles.h"
#include "gtest/gtest.h"
#include "tests/core/flat_grid.h"

namespace ridgeline {
namespace {

using ::ridgeline::testing::FlatGrid;
using ::ridgeline::testing::GridId;
using ::ridgeline::testing::GridRow;

// A sharp turn is a corner only with twice theta_l of defect behind it.
TEST(TurnCornersTest, SharpTurnsNeedSomeAngleDefect) {
  const TriMesh mesh = FlatGrid();
  std::vector<double> defect(mesh.n_vertices(), 0.0);
  const double lower = 20 * kRadPerDeg;
  defect[GridId(2, 5)] = 39.9 * kRadPerDeg;   // Below 2 * 20: no corner.
  defect[GridId(6, 5)] = -40.1 * kRadPerDeg;  // A saddle: |d| counts.
  std::vector<Subcurve> pieces = {GridRow(mesh, 5, 2, 6)};
  pieces[0].corner_front = pieces[0].corner_back = true;
  KeepTurnCornersWithDefect(defect, lower, pieces);
  EXPECT_FALSE(pieces[0].corner_front);
  EXPECT_TRUE(pieces[0].corner_back);
}

TEST(TurnCornersTest, UnmarkedEndsStayUnmarked) {
  const TriMesh mesh = FlatGrid();
  std::vector<double> defect(mesh.n_vertices(), 90 * kRadPerDeg);
  std::vector<Subcurve> pieces = {GridRow(mesh, 5, 2, 6)};
  KeepTurnCornersWithDefect(defect, 20 * kRadPerDeg, pieces);
  EXPECT_FALSE(pieces[0].corner_front || pieces[0].corner_back);
}

TEST(TurnCornersTest, OffClearsEveryMark) {
  const TriMesh mesh = FlatGrid();
  std::vector<Subcurve> pieces = {GridRow(mesh, 5, 2, 6),
                                  GridRow(mesh, 6, 2, 6)};
  for (Subcurve& s : pieces) s.corner_front = s.corner_back = true;
  ClearTurnCorners(pieces);
  for (const Subcurve& s : pieces) {
    EXPECT_FALSE(s.corner_front || s.corner_back);
  }
}

}  // namespace
}  // namespace ridgeline
