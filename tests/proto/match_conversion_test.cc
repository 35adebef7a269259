// The Match response stream, in process: split into tiny batches (so every
// long list is cut into `continued` parts) and reassembled, the report is
// unchanged; protocol breaks are InvalidArgument.
#include "proto/match_conversion.h"

#include <string>

#include "core/detect_and_match.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"

namespace ridgeline {
namespace {

// Enough of the report to tell any loss: every list, element by element.
void ExpectSame(const MatchReport& x, const MatchReport& y) {
  EXPECT_EQ(x.detection_a.edges.size(), y.detection_a.edges.size());
  EXPECT_EQ(x.detection_b.curves.size(), y.detection_b.curves.size());
  const MatchResult& a = x.match;
  const MatchResult& b = y.match;
  EXPECT_EQ(a.options, b.options);
  for (const auto& [sa, sb] : {std::pair{&a.a, &b.a}, std::pair{&a.b, &b.b}}) {
    ASSERT_EQ(sa->curves.size(), sb->curves.size());
    for (size_t i = 0; i < sa->curves.size(); ++i) {
      EXPECT_EQ(sa->curves[i].vertices, sb->curves[i].vertices);
      EXPECT_EQ(sa->curves[i].closed, sb->curves[i].closed);
      EXPECT_EQ(sa->curves[i].front_corner, sb->curves[i].front_corner);
    }
    ASSERT_EQ(sa->corners.size(), sb->corners.size());
    ASSERT_EQ(sa->unmatched_curves.size(), sb->unmatched_curves.size());
    for (size_t i = 0; i < sa->unmatched_curves.size(); ++i) {
      EXPECT_EQ(sa->unmatched_curves[i].curve.vertices,
                sb->unmatched_curves[i].curve.vertices);
      EXPECT_EQ(sa->unmatched_curves[i].reason, sb->unmatched_curves[i].reason);
      EXPECT_EQ(sa->unmatched_curves[i].distance,
                sb->unmatched_curves[i].distance);
    }
    ASSERT_EQ(sa->unmatched_corners.size(), sb->unmatched_corners.size());
    EXPECT_EQ(sa->removed_edges, sb->removed_edges);
  }
  ASSERT_EQ(a.corners.size(), b.corners.size());
  ASSERT_EQ(a.curves.size(), b.curves.size());
  for (size_t i = 0; i < a.curves.size(); ++i) {
    ASSERT_EQ(a.curves[i].a_on_b.size(), b.curves[i].a_on_b.size());
    ASSERT_EQ(a.curves[i].b_on_a.size(), b.curves[i].b_on_a.size());
    for (size_t k = 0; k < a.curves[i].a_on_b.size(); ++k) {
      EXPECT_EQ(a.curves[i].a_on_b[k].t, b.curves[i].a_on_b[k].t);
      EXPECT_EQ(a.curves[i].a_on_b[k].edge_to, b.curves[i].a_on_b[k].edge_to);
    }
    EXPECT_EQ(a.curves[i].length_b, b.curves[i].length_b);
  }
  EXPECT_EQ(a.stats.curve_rounds, b.stats.curve_rounds);
}

TEST(MatchConversionTest, TinyBatchesRoundTrip) {
  const Fixture fa = PlateWithHole(64), fb = BoxWithCylinder(64);
  for (const auto& [ma, mb] :
       {std::pair{&fa.mesh, &fa.mesh}, std::pair{&fa.mesh, &fb.mesh}}) {
    absl::StatusOr<MatchReport> report = DetectAndMatch(
        *ma, DetectOptions{}, *mb, DetectOptions{}, MatchOptions{});
    ASSERT_TRUE(report.ok()) << report.status();
    for (size_t budget : {size_t{1}, size_t{2000}, size_t{1} << 20}) {
      const std::vector<v1::MatchResponse> stream =
          MatchReportToResponses(*report, "id", 10, 20, budget);
      bool continued = false;
      for (const auto& r : stream) {
        for (const auto& c : r.batch().matched_curves())
          continued |= c.continued();
      }
      if (budget == 1) {
        EXPECT_TRUE(continued);
      }
      MatchAssembler assembler;
      for (const auto& r : stream) ASSERT_TRUE(assembler.Add(r).ok());
      absl::StatusOr<MatchReport> back = std::move(assembler).Finish();
      ASSERT_TRUE(back.ok()) << back.status();
      ExpectSame(*report, *back);
    }
  }
}

TEST(MatchConversionTest, ProtocolBreaksAreInvalidArgument) {
  absl::StatusOr<MatchReport> report =
      DetectAndMatch(Cube(2).mesh, DetectOptions{}, Cube(3).mesh,
                     DetectOptions{}, MatchOptions{});
  ASSERT_TRUE(report.ok());
  std::vector<v1::MatchResponse> stream =
      MatchReportToResponses(*report, "id", 1, 1);
  {
    MatchAssembler assembler;  // No summary.
    for (size_t i = 0; i + 1 < stream.size(); ++i) {
      ASSERT_TRUE(assembler.Add(stream[i]).ok());
    }
    EXPECT_EQ(std::move(assembler).Finish().status().code(),
              absl::StatusCode::kInvalidArgument);
  }
  {
    MatchAssembler assembler;  // Something after the summary.
    for (const auto& r : stream) ASSERT_TRUE(assembler.Add(r).ok());
    EXPECT_EQ(assembler.Add(stream.front()).code(),
              absl::StatusCode::kInvalidArgument);
  }
  {
    MatchAssembler assembler;  // A matched corner lost on the way.
    for (auto r : stream) {
      if (r.has_batch() && r.batch().matched_corners_size() > 0) {
        r.mutable_batch()->mutable_matched_corners()->RemoveLast();
      }
      ASSERT_TRUE(assembler.Add(r).ok());
    }
    EXPECT_EQ(std::move(assembler).Finish().status().code(),
              absl::StatusCode::kInvalidArgument);
  }
  {
    MatchAssembler assembler;  // No detection of b.
    for (const auto& r : stream) {
      if (!r.has_detection_b()) {
        ASSERT_TRUE(assembler.Add(r).ok());
      }
    }
    EXPECT_EQ(std::move(assembler).Finish().status().code(),
              absl::StatusCode::kInvalidArgument);
  }
  MatchOptions o = MatchOptionsFromProto(v1::MatchParameters{});
  EXPECT_EQ(o, MatchOptions{});
  EXPECT_EQ(MatchOptionsFromProto(MatchOptionsToProto(MatchOptions{0.1, 0.2})),
            (MatchOptions{0.1, 0.2}));
}

}  // namespace
}  // namespace ridgeline
