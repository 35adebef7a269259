// The pure verdicts of corner matching; MatchCorners and the passes run
// on real meshes in feature_matching_test.
#include "core/corner_matching.h"

#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;
using ::testing::FieldsAre;

Corner At(uint32_t vertex, int rank, CornerKind kind) {
  return Corner{vertex, rank, kind};
}

TEST(FalseCornersTest, OnlyUnmatchedTipsAndTurnsAreFalse) {
  const std::vector<Corner> corners = {
      At(1, 0, CornerKind::kTip),      At(2, 2, CornerKind::kTurn),
      At(3, 1, CornerKind::kTerminus), At(4, 3, CornerKind::kJunction),
      At(5, -1, CornerKind::kOpenEnd), At(6, 2, CornerKind::kTurn)};
  const std::vector<uint8_t> matched = {0, 0, 0, 0, 0, 1};
  EXPECT_THAT(
      FalseCorners(corners, matched),
      ElementsAre(FieldsAre(1, 0, CornerKind::kTip,
                            UnmatchedReason::kNoCornerWithinTolerance, true),
                  FieldsAre(2, 2, CornerKind::kTurn,
                            UnmatchedReason::kNoCornerWithinTolerance, true)));
}

TEST(FinalUnmatchedCornersTest, KeptUnmatchedAndTakenAwayBothListed) {
  const std::vector<Corner> before = {At(1, 1, CornerKind::kTerminus),
                                      At(5, 3, CornerKind::kJunction),
                                      At(7, 1, CornerKind::kTerminus)};
  const std::vector<Corner> now = {At(1, 1, CornerKind::kTerminus),
                                   At(7, 1, CornerKind::kTerminus)};
  const std::vector<uint8_t> matched = {1, 0};
  EXPECT_THAT(
      FinalUnmatchedCorners({}, before, now, matched),
      ElementsAre(FieldsAre(5, 3, CornerKind::kJunction,
                            UnmatchedReason::kCurveRemoved, true),
                  FieldsAre(7, 1, CornerKind::kTerminus,
                            UnmatchedReason::kNoCornerWithinTolerance, false)));
}

// Sorted by vertex, one entry each: a vertex still a corner (kept) wins
// over an earlier removal; between two removals the first judgement stays.
TEST(FinalUnmatchedCornersTest, OneVerdictPerVertexKeptWins) {
  const std::vector<UnmatchedCorner> judged = {
      {9, 0, CornerKind::kTip, UnmatchedReason::kNoCornerWithinTolerance, true},
      {4, 2, CornerKind::kTurn, UnmatchedReason::kNoCornerWithinTolerance,
       true}};
  const std::vector<Corner> before = {At(4, 2, CornerKind::kTurn),
                                      At(9, 1, CornerKind::kTerminus)};
  const std::vector<Corner> now = {At(9, 1, CornerKind::kTerminus)};
  const std::vector<uint8_t> matched = {0};
  EXPECT_THAT(
      FinalUnmatchedCorners(judged, before, now, matched),
      ElementsAre(FieldsAre(4, 2, CornerKind::kTurn,
                            UnmatchedReason::kNoCornerWithinTolerance, true),
                  FieldsAre(9, 1, CornerKind::kTerminus,
                            UnmatchedReason::kNoCornerWithinTolerance, false)));
}

}  // namespace
}  // namespace ridgeline
