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
using ::ridgeline::testing::kGridN;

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

// Gap steps (second_look.h) on noisy ground: row 5 is a crease of 20
// degrees in the crease angle, flat noise is 2, and one edge of the row
// reads 8 (noise pushed it down).
class GapStepTest : public SecondLookTest {
 protected:
  static constexpr int kGapColumn = 5;  // The edge (5, 5)-(6, 5).
  GapStepTest() : noisy_(mesh_.n_vertices(), 1) {
    std::fill(crease_.begin(), crease_.end(), 2 * kRadPerDeg);
    for (int e : GridRow(mesh_, 5, 0, kGridN).edges)
      crease_[e] = 20 * kRadPerDeg;
    crease_[GapEdge()] = 8 * kRadPerDeg;
  }
  int GapEdge() const {
    return EdgeBetween(mesh_, GridId(kGapColumn, 5), GridId(kGapColumn + 1, 5));
  }
  int64_t RunWith(const std::vector<uint8_t>* noisy, int short_edges = kShort) {
    const GrowingThresholds growing(mesh_, crease_, kFace, noisy);
    auto again = look_.Run(
        mesh_, crease_, short_edges, /*parallel_curves=*/true,
        /*rungs=*/true, /*crisp=*/{}, strength_, features_, nullptr, &growing);
    EXPECT_TRUE(again.ok());
    return again.value_or(-1);
  }
  const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};
  std::vector<uint8_t> noisy_;
};

// A dropped piece one weak edge short of a known curve is kept with that
// edge once both its ends are known; not on clean ground, and not with the
// gap steps off.
TEST_F(GapStepTest, StepIntoAKnownFeatureJoinsTwoFeatures) {
  features_.AssertSubcurve(GridRow(mesh_, 5, kGapColumn + 1, kGridN));
  features_.AssertEdge(EdgeBetween(mesh_, GridId(2, 4), GridId(2, 5)));
  look_.Keep(GridRow(mesh_, 5, 2, kGapColumn));  // 4 edges, short.
  EXPECT_EQ(Run(), 0);                           // No gap steps.
  EXPECT_EQ(RunWith(nullptr), 0);                // Clean ground.
  EXPECT_EQ(RunWith(&noisy_), 1);
  EXPECT_TRUE(features_.feature()[GapEdge()]);
}

// A step into the middle of a known curve (a rim the piece runs into) is
// not taken, however weak the rest: only an open end closes a gap.
TEST_F(GapStepTest, NoStepIntoTheMiddleOfACurve) {
  features_.AssertSubcurve(GridRow(mesh_, 5, kGapColumn + 1, kGridN));
  features_.AssertEdge(
      EdgeBetween(mesh_, GridId(kGapColumn + 1, 4), GridId(kGapColumn + 1, 5)));
  features_.AssertEdge(EdgeBetween(mesh_, GridId(2, 4), GridId(2, 5)));
  look_.Keep(GridRow(mesh_, 5, 2, kGapColumn));
  EXPECT_EQ(RunWith(&noisy_), 0);
  EXPECT_FALSE(features_.feature()[GapEdge()]);
}

// The step never makes a piece long enough by itself: with one end known
// only, the piece stays dropped.
TEST_F(GapStepTest, StepNeedsBothEndsKnown) {
  features_.AssertSubcurve(GridRow(mesh_, 5, kGapColumn + 1, kGridN));
  look_.Keep(GridRow(mesh_, 5, 2, kGapColumn));
  EXPECT_EQ(RunWith(&noisy_), 0);
  EXPECT_FALSE(features_.feature()[GapEdge()]);
}

// Two dropped pieces of one crease, cut by the weak edge, are judged as one
// when one's far end is known and each has l edges: 4 + 1 + 4 edges is
// long enough for two weak ends (2 x 4), each alone is not; with l = 6
// nothing is long enough.
TEST_F(GapStepTest, StepJoinsTwoDroppedPieces) {
  features_.AssertEdge(EdgeBetween(mesh_, GridId(1, 4), GridId(1, 5)));
  look_.Keep(GridRow(mesh_, 5, 1, kGapColumn));
  look_.Keep(GridRow(mesh_, 5, kGapColumn + 1, kGridN));
  EXPECT_EQ(RunWith(nullptr, 4), 0);
  EXPECT_EQ(RunWith(&noisy_, 6), 0);
  EXPECT_EQ(RunWith(&noisy_, 4), 1);
  for (int e : GridRow(mesh_, 5, 1, kGridN).edges) {
    EXPECT_TRUE(features_.feature()[e]);
  }
}

}  // namespace
}  // namespace ridgeline
