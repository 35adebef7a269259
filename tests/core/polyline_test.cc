#include "core/polyline.h"

#include <cmath>
#include <utility>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;

// Positions 0..3: the unit square's corners, counter-clockwise from the
// origin; 4: the square's centre.
const std::vector<Vec3> kSquare = {
    {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}};

FeatureCurve Curve(std::vector<uint32_t> vertices, bool closed) {
  FeatureCurve curve;
  curve.vertices = std::move(vertices);
  curve.closed = closed;
  return curve;
}

TEST(PolylineTest, ChainEdgesOfLinkAndLoop) {
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  auto collect = [&](uint32_t u, uint32_t v) { edges.emplace_back(u, v); };
  ForEachChainEdge(Curve({0, 1, 2}, false), collect);
  EXPECT_THAT(edges, ElementsAre(std::pair{0u, 1u}, std::pair{1u, 2u}));
  edges.clear();
  ForEachChainEdge(Curve({0, 1, 2}, true), collect);
  EXPECT_THAT(edges, ElementsAre(std::pair{0u, 1u}, std::pair{1u, 2u},
                                 std::pair{2u, 0u}));
}

TEST(PolylineTest, LinkHasArcLengthsAndNoRepeat) {
  const Polyline line = MakePolyline(Curve({0, 1, 2}, false), kSquare);
  EXPECT_THAT(line.ids, ElementsAre(0, 1, 2));
  EXPECT_THAT(line.arc, ElementsAre(0, 1, 2));
  EXPECT_EQ(line.length(), 2);
  EXPECT_EQ(line.vertex_count(), 3u);
  EXPECT_FALSE(line.closed);
}

TEST(PolylineTest, LoopRepeatsItsFirstVertex) {
  const Polyline loop = MakePolyline(Curve({0, 1, 2, 3}, true), kSquare);
  EXPECT_THAT(loop.ids, ElementsAre(0, 1, 2, 3, 0));
  EXPECT_EQ(loop.length(), 4);
  EXPECT_EQ(loop.vertex_count(), 4u);
  EXPECT_TRUE(loop.closed);
  EXPECT_EQ(MakePolyline(FeatureCurve{}, kSquare).length(), 0);
}

TEST(PolylineTest, ProjectFindsTheNearestPointAndItsArcLength) {
  const Polyline line = MakePolyline(Curve({0, 1, 2}, false), kSquare);
  PolylineProjection p = Project(line, {1.5, 0.25, 0});
  EXPECT_DOUBLE_EQ(p.arc_length, 1.25);
  EXPECT_DOUBLE_EQ(p.distance, 0.5);
  // Beyond the end: the end itself.
  p = Project(line, {1, 3, 0});
  EXPECT_DOUBLE_EQ(p.arc_length, 2);
  EXPECT_DOUBLE_EQ(p.distance, 2);
  // Equally near the two segments (on the diagonal): the first wins.
  p = Project(line, {2, 0, 0});
  EXPECT_DOUBLE_EQ(p.arc_length, 1);
  EXPECT_DOUBLE_EQ(p.distance, 1);
}

TEST(PolylineTest, ProjectOntoOnePointOrNothing) {
  const Polyline point = MakePolyline(Curve({2}, false), kSquare);
  EXPECT_DOUBLE_EQ(Project(point, {1, 3, 0}).distance, 2);
  EXPECT_EQ(Project(point, {1, 3, 0}).arc_length, 0);
  EXPECT_TRUE(std::isinf(Project(Polyline{}, {0, 0, 0}).distance));
}

TEST(PolylineTest, PointAtFindsTheSegmentAndParameter) {
  const Polyline line = MakePolyline(Curve({0, 1, 2}, false), kSquare);
  PolylinePoint p = PointAt(line, 1.25, {1, 0.25, 0});
  EXPECT_EQ(p.edge_from, 1u);
  EXPECT_EQ(p.edge_to, 2u);
  EXPECT_DOUBLE_EQ(p.t, 0.25);
  EXPECT_DOUBLE_EQ(p.distance, 0);
  // A vertex belongs to the segment it starts.
  p = PointAt(line, 1, {1, 0, 0});
  EXPECT_EQ(p.edge_from, 1u);
  EXPECT_EQ(p.t, 0);
  // Clamped at both ends.
  p = PointAt(line, -5, {0, 0, 2});
  EXPECT_EQ(p.edge_from, 0u);
  EXPECT_EQ(p.t, 0);
  EXPECT_DOUBLE_EQ(p.distance, 2);
  p = PointAt(line, 7, {1, 1, 0});
  EXPECT_EQ(p.edge_from, 1u);
  EXPECT_EQ(p.edge_to, 2u);
  EXPECT_EQ(p.t, 1);
}

TEST(PolylineTest, PointAtOnePointOrNothing) {
  const Polyline point = MakePolyline(Curve({4}, false), kSquare);
  const PolylinePoint p = PointAt(point, 3, {0.5, 0.5, 1});
  EXPECT_EQ(p.edge_from, 4u);
  EXPECT_EQ(p.edge_to, 4u);
  EXPECT_DOUBLE_EQ(p.distance, 1);
  const PolylinePoint none = PointAt(Polyline{}, 0, {1, 1, 1});
  EXPECT_EQ(none.edge_from, 0u);
  EXPECT_EQ(none.distance, 0);
}

TEST(PolylineTest, CutLoopStartsAndEndsAtTheNearestVertex) {
  const Polyline loop = MakePolyline(Curve({0, 1, 2, 3}, true), kSquare);
  const Polyline open = CutLoopAt(loop, {1.2, 0.9, 0});
  EXPECT_THAT(open.ids, ElementsAre(2, 3, 0, 1, 2));
  EXPECT_THAT(open.arc, ElementsAre(0, 1, 2, 3, 4));
  EXPECT_FALSE(open.closed);
  // Equally near all four: the first.
  EXPECT_THAT(CutLoopAt(loop, kSquare[4]).ids, ElementsAre(0, 1, 2, 3, 0));
}

}  // namespace
}  // namespace ridgeline
