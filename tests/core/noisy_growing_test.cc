// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/noisy_growing.h"

#include <cmath>

#include "core/angles.h"
#include "core/line_smoothing.h"
#include "core/local_noise.h"
#include "gtest/gtest.h"
#include "tests/core/flat_grid.h"

namespace ridgeline {
namespace {

using ::ridgeline::testing::FlatGrid;
using ::ridgeline::testing::GridId;

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

void ExpectSame(const UrlThresholds& a, const UrlThresholds& b) {
  EXPECT_EQ(a.upper_rad, b.upper_rad);
  EXPECT_EQ(a.lower_rad, b.lower_rad);
  EXPECT_EQ(a.ratio, b.ratio);
  EXPECT_EQ(a.straight_rad, b.straight_rad);
}

TEST(NoisyGrowingTest, CleanGroundAndTheRuleOffKeepThePapersThresholds) {
  const TriMesh mesh = FlatGrid();
  const std::vector<double> crease(mesh.n_edges(), 4 * kRadPerDeg);
  std::vector<uint8_t> noisy(mesh.n_vertices(), 0);
  noisy[GridId(5, 5)] = 1;
  const GrowingThresholds local(mesh, crease, kFace, &noisy);
  ExpectSame(local.At(GridId(2, 2)), kFace);
  const GrowingThresholds off(mesh, crease, kFace, nullptr);
  ExpectSame(off.At(GridId(5, 5)), kFace);
}

// Every edge at 4 degrees of noise: theta_l rises to 3 x 4 degrees, the
// ratio falls to 2, and 15-degree turns count as straight on.
TEST(NoisyGrowingTest, NoisyVerticesGrowByTheNoisyRules) {
  const TriMesh mesh = FlatGrid();
  const std::vector<double> crease(mesh.n_edges(), 4 * kRadPerDeg);
  std::vector<uint8_t> noisy(mesh.n_vertices(), 0);
  noisy[GridId(5, 5)] = 1;
  const UrlThresholds g =
      GrowingThresholds(mesh, crease, kFace, &noisy).At(GridId(5, 5));
  EXPECT_EQ(g.upper_rad, kFace.upper_rad);
  EXPECT_EQ(g.ratio, kNoisyGrowRatio);
  EXPECT_NEAR(g.lower_rad, kNoisyGrowLowerFactor * 4 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(g.straight_rad, kLineStraightMaxDeg * kRadPerDeg, 1e-12);
  // Faint noise never lowers theta_l below the caller's.
  const std::vector<double> faint(mesh.n_edges(), 0.5 * kRadPerDeg);
  EXPECT_EQ(
      GrowingThresholds(mesh, faint, kFace, &noisy).At(GridId(5, 5)).lower_rad,
      kFace.lower_rad);
}

}  // namespace
}  // namespace ridgeline
