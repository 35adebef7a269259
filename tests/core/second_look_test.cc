// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/second_look.h"

#include <cmath>

#include "core/angles.h"
#include "gtest/gtest.h"
#include "tests/core/flat_grid.h"

namespace ridgeline {
namespace {

using ::ridgeline::testing::FlatGrid;
using ::ridgeline::testing::GridId;
using ::ridgeline::testing::GridRow;

const UrlThresholds kDefect{80 * kRadPerDeg, 20 * kRadPerDeg, 3};
constexpr int kShort = 6;

// A flat grid (no angle defect anywhere, nothing known): a short row is
// short-false on its own.
class SecondLookTest : public ::testing::Test {
 protected:
  SecondLookTest()
      : mesh_(FlatGrid()),
        defect_(mesh_.n_vertices(), 0.0),
        crease_(mesh_.n_edges(), 30 * kRadPerDeg),
        strength_(mesh_, defect_, kDefect),
        features_(mesh_, no_non_manifold_),
        look_(static_cast<int>(mesh_.n_vertices())) {}

  int64_t Run(bool parallel_curves = true) {
    auto again =
        look_.Run(mesh_, crease_, kShort, parallel_curves,
                  /*rungs=*/true, /*crisp=*/{}, strength_, features_, nullptr);
    EXPECT_TRUE(again.ok());
    return again.value_or(-1);
  }

  TriMesh mesh_;
  std::vector<double> defect_;
  std::vector<double> crease_;
  std::vector<bool> no_non_manifold_;
  AngleDefectStrength strength_;
  AssertedFeatures features_;
  SecondLook look_;
};

TEST_F(SecondLookTest, EndsWhereThreeCurvesEndAreCorners) {
  const Subcurve s = GridRow(mesh_, 5, 2, 5);  // 3 edges < 2 * 6.
  look_.Keep(s);
  for (int curve = 0; curve < 2; ++curve) look_.CountCurveEnds({s});
  EXPECT_EQ(Run(), 0);  // Two curves end there: not yet a corner.
  look_.CountCurveEnds({s});
  EXPECT_EQ(Run(), 1);  // Three.
  for (int e : s.edges) EXPECT_TRUE(features_.feature()[e]);
  EXPECT_EQ(Run(), 0);  // Asserted once only.
}

// Pieces of one curve meet at every break: one curve counts once there.
TEST_F(SecondLookTest, OneCurveCountsOnceAtEachEnd) {
  const Subcurve a = GridRow(mesh_, 5, 2, 5);
  const Subcurve b = GridRow(mesh_, 5, 5, 8);
  look_.CountCurveEnds({a, b});
  EXPECT_EQ(look_.curve_ends()[GridId(5, 5)], 1);
  EXPECT_EQ(look_.curve_ends()[GridId(2, 5)], 1);
  EXPECT_EQ(look_.curve_ends()[GridId(4, 5)], 0);
}

// A lone edge or two with no known end stays dropped; once an end is known
// it is judged again and kept.
TEST_F(SecondLookTest, TinyPiecesNeedAKnownEnd) {
  const Subcurve tiny = GridRow(mesh_, 5, 2, 4);  // 2 edges: 4 < 6.
  look_.Keep(tiny);
  for (int curve = 0; curve < 3; ++curve) look_.CountCurveEnds({tiny});
  EXPECT_EQ(Run(), 0);
  features_.AssertEdge(EdgeBetween(mesh_, GridId(4, 5), GridId(4, 6)));
  EXPECT_EQ(Run(), 1);
}

// A piece that hugs a known curve all along is long-false, unless it is as
// sharp as that curve and the parallel-curves rule is on.
TEST_F(SecondLookTest, LongFalsenessAsTheParallelRuleSays) {
  features_.AssertSubcurve(GridRow(mesh_, 4, 0, 10));
  const Subcurve s = GridRow(mesh_, 5, 2, 5);
  for (int curve = 0; curve < 3; ++curve) look_.CountCurveEnds({s});
  look_.Keep(s);
  EXPECT_EQ(Run(/*parallel_curves=*/false), 0);
  EXPECT_EQ(Run(/*parallel_curves=*/true), 1);
}

}  // namespace
}  // namespace ridgeline
