#include "proto/wire_conversion.h"

#include <cstdint>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/detection_expectations.h"

namespace ridgeline {
namespace {

DetectionResult SampleResult() {
  DetectionResult r;
  r.vertices = 100000;
  r.faces = 200000;
  r.options.face_angle_upper_deg = 33.5;
  for (uint32_t i = 0; i < 3000; ++i) r.edges.push_back({i, i + 7, 41.25 + i});
  for (uint32_t i = 0; i < 500; ++i) {
    r.corners.push_back({i * 3, static_cast<int>(i % 5) - 1,
                         i % 2 ? CornerKind::kJunction : CornerKind::kOpenEnd});
  }
  FeatureCurve loop;
  loop.closed = true;
  for (uint32_t v = 0; v < 20000; ++v) loop.vertices.push_back(v * 5 + 99999);
  r.curves.push_back(loop);
  FeatureCurve link;
  link.vertices = {1, 2, 3};
  link.front_corner = 4;
  link.back_corner = 9;
  r.curves.push_back(link);
  r.curves.push_back(FeatureCurve{});
  r.intake.duplicate_faces = 3;
  r.intake.first_duplicate_face = 17;
  r.stats.seeds = 12;
  r.timings = {{"decode", 0.5}, {"intake", 1.25}};
  return r;
}

void ExpectSameResult(const DetectionResult& a, const DetectionResult& b) {
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_TRUE(a.options == b.options);
  ExpectSameDetection(a, b);
  EXPECT_EQ(a.intake.duplicate_faces, b.intake.duplicate_faces);
  EXPECT_EQ(a.intake.first_duplicate_face, b.intake.first_duplicate_face);
  EXPECT_EQ(a.stats.seeds, b.stats.seeds);
  ASSERT_EQ(a.timings.size(), b.timings.size());
  EXPECT_EQ(a.timings[1].stage, b.timings[1].stage);
  EXPECT_EQ(a.timings[1].seconds, b.timings[1].seconds);
}

TEST(WireConversionTest, BatchesStayUnderTheBudgetAndReassemble) {
  const DetectionResult in = SampleResult();
  for (size_t budget : {size_t{1} << 10, size_t{16} << 10, size_t{256} << 10}) {
    const std::vector<v1::DetectResponse> stream =
        ResultToResponses(in, "req-7", 1234, budget);
    ASSERT_TRUE(stream.back().has_summary());
    EXPECT_EQ(stream.back().summary().request_id(), "req-7");
    EXPECT_EQ(stream.back().summary().received_bytes(), 1234);
    for (const v1::DetectResponse& r : stream) {
      EXPECT_LE(r.ByteSizeLong(), budget + 64) << "budget " << budget;
    }
    if (budget < 100000) {
      EXPECT_GT(stream.size(), 3u);
    }
    ResultAssembler assembler;
    for (const v1::DetectResponse& r : stream) {
      ASSERT_TRUE(assembler.Add(r).ok());
    }
    absl::StatusOr<DetectionResult> out = std::move(assembler).Finish();
    ASSERT_TRUE(out.ok()) << out.status();
    ExpectSameResult(in, *out);
  }
}

// SampleResult with what DescribeFeatures adds: positions, curve
// geometry, edge-to-curve indices and a patch segmentation of every face.
DetectionResult DescribedResult() {
  DetectionResult r = SampleResult();
  for (size_t i = 0; i < r.corners.size(); ++i) {
    r.corner_positions.push_back({0.5 * i, -1.0 * i, 1e-9 * i});
  }
  r.curve_geometry = {{12.5, CurveSign::kConvex},
                      {0.25, CurveSign::kConcave},
                      {0, CurveSign::kNone}};
  for (size_t i = 0; i < r.edges.size(); ++i) {
    r.feature_edge_curves.push_back(static_cast<int32_t>(i % 4) - 1);
  }
  for (int64_t f = 0; f < r.faces; ++f) {
    r.patches.face_patch.push_back(f % 7 == 6 ? -1
                                              : static_cast<int32_t>(f % 3));
  }
  for (int p = 0; p < 3; ++p) {
    r.patches.patches.push_back({100 + p, 2.5 * p, {0, 1}, {3, 4, 5}});
  }
  r.patches.curve_patches = {{0, 1}, {2}, {}};
  return r;
}

TEST(WireConversionTest, GeometryAndPatchesSurviveTheStream) {
  const DetectionResult in = DescribedResult();
  for (size_t budget : {size_t{1} << 10, size_t{256} << 10}) {
    const std::vector<v1::DetectResponse> stream =
        ResultToResponses(in, "req", 1, budget);
    EXPECT_EQ(stream.back().summary().patch_count(), 3);
    EXPECT_EQ(stream.back().summary().face_patch_count(), in.faces);
    for (const v1::DetectResponse& r : stream) {
      EXPECT_LE(r.ByteSizeLong(), budget + 64) << "budget " << budget;
    }
    ResultAssembler assembler;
    for (const v1::DetectResponse& r : stream)
      ASSERT_TRUE(assembler.Add(r).ok());
    absl::StatusOr<DetectionResult> out = std::move(assembler).Finish();
    ASSERT_TRUE(out.ok()) << out.status();
    ExpectSameResult(in, *out);
    EXPECT_EQ(out->corner_positions, in.corner_positions);
    EXPECT_EQ(out->feature_edge_curves, in.feature_edge_curves);
    EXPECT_EQ(out->patches.face_patch, in.patches.face_patch);
    EXPECT_EQ(out->patches.curve_patches, in.patches.curve_patches);
    ASSERT_EQ(out->curve_geometry.size(), 3u);
    EXPECT_EQ(out->curve_geometry[0].length, 12.5);
    EXPECT_EQ(out->curve_geometry[1].sign, CurveSign::kConcave);
    ASSERT_EQ(out->patches.patches.size(), 3u);
    EXPECT_EQ(out->patches.patches[2].faces, 102);
    EXPECT_EQ(out->patches.patches[2].area, 5.0);
    EXPECT_EQ(out->patches.patches[2].corners,
              (std::vector<uint32_t>{3, 4, 5}));
  }
}

TEST(WireConversionTest, AssemblerRejectsPatchIdsOutOfRange) {
  DetectionResult in = DescribedResult();
  in.patches.face_patch[5] = 3;  // Only 0..2 exist.
  ResultAssembler assembler;
  for (const v1::DetectResponse& r : ResultToResponses(in, "r", 1)) {
    ASSERT_TRUE(assembler.Add(r).ok());
  }
  absl::StatusOr<DetectionResult> out = std::move(assembler).Finish();
  EXPECT_EQ(out.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(out.status().message()),
              ::testing::HasSubstr("patch id 3"));
}

TEST(WireConversionTest, AssemblerRejectsBrokenStreams) {
  const std::vector<v1::DetectResponse> stream =
      ResultToResponses(SampleResult(), "r", 1, 1 << 10);
  {
    ResultAssembler missing_summary;
    for (size_t i = 0; i + 1 < stream.size(); ++i) {
      ASSERT_TRUE(missing_summary.Add(stream[i]).ok());
    }
    EXPECT_FALSE(std::move(missing_summary).Finish().ok());
  }
  {
    ResultAssembler dropped_batch;
    for (size_t i = 1; i < stream.size(); ++i)
      (void)dropped_batch.Add(stream[i]);
    EXPECT_FALSE(std::move(dropped_batch).Finish().ok());
  }
  {
    ResultAssembler after_summary;
    for (const auto& r : stream) ASSERT_TRUE(after_summary.Add(r).ok());
    EXPECT_FALSE(after_summary.Add(stream.front()).ok());
  }
  {
    v1::DetectResponse bad_kind;
    bad_kind.mutable_batch()->add_feature_vertices()->set_kind(
        static_cast<v1::CornerKind>(42));
    ResultAssembler assembler;
    EXPECT_FALSE(assembler.Add(bad_kind).ok());
  }
}

TEST(WireConversionTest, UnsetParametersTakeTheCoreDefaults) {
  v1::DetectParameters p;
  EXPECT_TRUE(*OptionsFromProto(p) == DetectOptions{});
  EXPECT_EQ(OptionsToProto(DetectOptions{}).rules_off_size(), 0);
  p.set_edge_angle_ratio(2.5);
  p.set_short_length_edges(0);
  p.set_adaptive_rules(false);
  const DetectOptions o = *OptionsFromProto(p);
  EXPECT_FALSE(o.adaptive_rules);
  EXPECT_EQ(o.edge_angle_ratio, 2.5);
  EXPECT_EQ(o.short_length_edges, 0);
  EXPECT_EQ(o.face_angle_upper_deg, DetectOptions{}.face_angle_upper_deg);
  EXPECT_TRUE(*OptionsFromProto(OptionsToProto(o)) == o);
  EXPECT_TRUE(OptionsToProto(o).has_face_angle_lower_deg());
}

// Every rule by its RuleFields() name, so a rule added there needs no edit
// here or in the conversion.
TEST(WireConversionTest, EachRuleIsSwitchedOffByItsName) {
  for (const DetectOptions::NamedRule& rule : DetectOptions::RuleFields()) {
    SCOPED_TRACE(rule.name);
    v1::DetectParameters p;
    p.add_rules_off(rule.name);
    p.add_rules_off(rule.name);  // Twice counts once.
    const absl::StatusOr<DetectOptions> o = OptionsFromProto(p);
    ASSERT_TRUE(o.ok()) << o.status();
    DetectOptions expected;
    expected.rules.*rule.field = false;
    EXPECT_TRUE(*o == expected);
    const v1::DetectParameters echoed = OptionsToProto(*o);
    ASSERT_EQ(echoed.rules_off_size(), 1);
    EXPECT_EQ(echoed.rules_off(0), rule.name);
    EXPECT_TRUE(*OptionsFromProto(echoed) == *o);
  }
  DetectOptions all_off;
  all_off.rules = DetectOptions::RulesOff();
  EXPECT_EQ(OptionsToProto(all_off).rules_off_size(),
            static_cast<int>(DetectOptions::RuleFields().size()));
  EXPECT_TRUE(*OptionsFromProto(OptionsToProto(all_off)) == all_off);
}

TEST(WireConversionTest, AnUnknownRuleIsRefusedByNameWithTheKnownOnes) {
  v1::DetectParameters p;
  p.add_rules_off("second_look");
  p.add_rules_off("crease_gap");
  const absl::StatusOr<DetectOptions> o = OptionsFromProto(p);
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(o.status().message()),
              ::testing::StartsWith("rules_off: unknown detector rule "
                                    "\"crease_gap\""));
  for (const DetectOptions::NamedRule& rule : DetectOptions::RuleFields()) {
    EXPECT_THAT(o.status().message(), ::testing::HasSubstr(rule.name));
  }
  // A summary naming a rule this client does not know is refused too.
  v1::DetectResponse summary;
  *summary.mutable_summary()->mutable_parameters() = p;
  ResultAssembler assembler;
  EXPECT_EQ(assembler.Add(summary).code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ridgeline
