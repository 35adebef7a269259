#include "core/curve_correspondence.h"

#include <utility>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

// Two meshes' vertices on the x axis and around a square: mesh A's ids and
// mesh B's ids index one position list here, which is all the geometry
// needs.
//  0..4: x = 0, 1, 2, 3, 4 on the axis (curve A's link).
//  5..7: x = 0, 2, 4 (a coarser link over the same stretch).
//  8..9: x = 1, 3 (a shorter one, inside it).
//  10..13: unit square corners counter-clockwise; 14..17 the same square
//  starting at another corner, clockwise.
const std::vector<Vec3> kPoints = {
    {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {0, 0, 0},
    {2, 0, 0}, {4, 0, 0}, {1, 0, 0}, {3, 0, 0}, {0, 0, 0}, {1, 0, 0},
    {1, 1, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}};

Polyline Line(std::vector<uint32_t> vertices, bool closed = false) {
  FeatureCurve curve;
  curve.vertices = std::move(vertices);
  curve.closed = closed;
  return MakePolyline(curve, kPoints);
}

std::vector<uint32_t> Vertices(const std::vector<CurvePoint>& points) {
  std::vector<uint32_t> out;
  for (const CurvePoint& p : points) out.push_back(p.vertex);
  return out;
}

double WorstDistance(const MatchedCurve& m) {
  double worst = 0;
  for (const auto* side : {&m.a_on_b, &m.b_on_a}) {
    for (const CurvePoint& p : *side) worst = std::max(worst, p.distance);
  }
  return worst;
}

TEST(CurveCorrespondenceTest, SameLinkAtTwoResolutions) {
  const MatchedCurve m = Correspond(Line({0, 1, 2, 3, 4}), Line({5, 6, 7}));
  EXPECT_FALSE(m.reversed);
  EXPECT_EQ(m.length_a, 4);
  EXPECT_EQ(m.length_b, 4);
  EXPECT_THAT(Vertices(m.a_on_b), ::testing::ElementsAre(0, 1, 2, 3, 4));
  EXPECT_THAT(Vertices(m.b_on_a), ::testing::ElementsAre(5, 6, 7));
  EXPECT_EQ(WorstDistance(m), 0);
  // Vertex 1 (x = 1) lands halfway along b's first edge.
  EXPECT_EQ(m.a_on_b[1].edge_from, 5u);
  EXPECT_EQ(m.a_on_b[1].edge_to, 6u);
  EXPECT_DOUBLE_EQ(m.a_on_b[1].t, 0.5);
}

TEST(CurveCorrespondenceTest, LinkRunningTheOtherWay) {
  const MatchedCurve m = Correspond(Line({0, 1, 2, 3, 4}), Line({7, 6, 5}));
  EXPECT_TRUE(m.reversed);
  EXPECT_EQ(WorstDistance(m), 0);
  EXPECT_THAT(Vertices(m.b_on_a), ::testing::ElementsAre(7, 6, 5));
}

// The longer curve's vertices past the shorter one's ends map to those
// ends; the shorter one's lie on the longer one exactly.
TEST(CurveCorrespondenceTest, OverhangIsClampedToTheEnds) {
  const MatchedCurve m = Correspond(Line({0, 1, 2, 3, 4}), Line({8, 9}));
  EXPECT_FALSE(m.reversed);
  EXPECT_DOUBLE_EQ(m.a_on_b[0].distance, 1);  // x = 0 onto x = 1.
  EXPECT_DOUBLE_EQ(m.a_on_b[4].distance, 1);  // x = 4 onto x = 3.
  EXPECT_DOUBLE_EQ(m.a_on_b[2].distance, 0);
  for (const CurvePoint& p : m.b_on_a) EXPECT_DOUBLE_EQ(p.distance, 0);
}

TEST(CurveCorrespondenceTest, LoopsWithAnotherStartAndDirection) {
  const MatchedCurve m =
      Correspond(Line({10, 11, 12, 13}, true), Line({14, 15, 16, 17}, true));
  EXPECT_TRUE(m.reversed);
  EXPECT_EQ(m.length_a, 4);
  EXPECT_EQ(m.length_b, 4);
  ASSERT_EQ(m.a_on_b.size(), 4u);  // One per distinct vertex.
  ASSERT_EQ(m.b_on_a.size(), 4u);
  EXPECT_NEAR(WorstDistance(m), 0, 1e-12);
}

// A loop against a link from a corner back to itself: both are loops.
TEST(CurveCorrespondenceTest, LinkBackToItsStartIsALoop) {
  const MatchedCurve m =
      Correspond(Line({10, 11, 12, 13}, true), Line({16, 15, 14, 17, 16}));
  EXPECT_FALSE(m.reversed);
  EXPECT_EQ(m.b_on_a.size(), 5u);
  EXPECT_NEAR(WorstDistance(m), 0, 1e-12);
}

// A loop against a link: the loop is cut where the link begins, so its
// points are listed from there.
TEST(CurveCorrespondenceTest, LoopAgainstLinkIsCutWhereTheLinkBegins) {
  const MatchedCurve m =
      Correspond(Line({10, 11, 12, 13}, true), Line({15, 14, 17}));
  EXPECT_FALSE(m.reversed);
  EXPECT_THAT(Vertices(m.a_on_b), ::testing::ElementsAre(11, 12, 13, 10));
  EXPECT_THAT(Vertices(m.b_on_a), ::testing::ElementsAre(15, 14, 17));
  EXPECT_EQ(m.a_on_b[0].distance, 0);
  EXPECT_EQ(m.b_on_a[0].distance, 0);
}

TEST(CurveCorrespondenceTest, TooShortToCorrespond) {
  const MatchedCurve m = Correspond(Line({0, 1}), Line({5}));
  EXPECT_EQ(m.length_a, 1);
  EXPECT_EQ(m.length_b, 0);
  EXPECT_TRUE(m.a_on_b.empty());
  EXPECT_TRUE(m.b_on_a.empty());
}

}  // namespace
}  // namespace ridgeline
