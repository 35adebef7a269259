#include "core/detect_options.h"

#include <limits>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

TEST(DetectOptionsTest, PaperPresetIsValid) {
  EXPECT_TRUE(ValidateDetectOptions(DetectOptions::Paper()).ok());
  EXPECT_TRUE(ValidateDetectOptions(DetectOptions{}).ok());
}

TEST(DetectOptionsTest, PaperPresetHasThePapersValues) {
  const DetectOptions paper = DetectOptions::Paper();
  EXPECT_EQ(paper.face_angle_upper_deg, 40);
  EXPECT_EQ(paper.face_angle_lower_deg, 5);
  EXPECT_EQ(paper.face_angle_ratio, 4);
  EXPECT_EQ(paper.angle_defect_upper_deg, 80);
  EXPECT_EQ(paper.angle_defect_lower_deg, 20);
  EXPECT_EQ(paper.angle_defect_ratio, 3);
  EXPECT_EQ(paper.edge_angle_upper_deg, 80);
  EXPECT_EQ(paper.edge_angle_lower_deg, 15);
  EXPECT_EQ(paper.edge_angle_ratio, 2);
  EXPECT_EQ(paper.short_length_edges, 6);
  EXPECT_FALSE(paper.adaptive_rules);
  EXPECT_EQ(paper.rules, DetectOptions::RulesOff());
  // Speed only: results are the same either way (detect_test).
  EXPECT_TRUE(paper.hub_index);
}

// Every rule is on by default and off in RulesOff(), field by field: a
// field added to Rules but forgotten in RulesOff() or operator== fails
// here.
TEST(DetectOptionsTest, EveryRuleIsOnByDefaultAndOffInRulesOff) {
  using Rules = DetectOptions::Rules;
  const std::vector<bool Rules::*> fields = {
      &Rules::local_noise,         &Rules::line_averaging,
      &Rules::noisy_growing,       &Rules::noisy_crisp_floor,
      &Rules::smooth_turning,      &Rules::crisp_seeds,
      &Rules::wide_curve_strength, &Rules::turn_corners,
      &Rules::parallel_curves,     &Rules::second_look,
      &Rules::topology_rules};
  EXPECT_EQ(sizeof(Rules), fields.size() * sizeof(bool));
  const Rules on;
  const Rules off = DetectOptions::RulesOff();
  for (bool Rules::*field : fields) {
    EXPECT_TRUE(on.*field);
    EXPECT_FALSE(off.*field);
    Rules one_off = on;
    one_off.*field = false;
    EXPECT_FALSE(one_off == on);
  }
}

TEST(DetectOptionsTest, DefaultsAreThePapersTenPlusRidgelinesRules) {
  DetectOptions defaults;
  EXPECT_TRUE(defaults.adaptive_rules);
  EXPECT_EQ(defaults.edge_angle_lower_deg, 30);  // Noise; see the header.
  defaults.adaptive_rules = false;
  defaults.edge_angle_lower_deg = 15;
  EXPECT_FALSE(defaults == DetectOptions::Paper());
  defaults.rules = DetectOptions::RulesOff();
  EXPECT_EQ(defaults, DetectOptions::Paper());
}

TEST(DetectOptionsTest, NamesTheBadField) {
  DetectOptions options;
  options.face_angle_lower_deg = 0;
  absl::Status status = ValidateDetectOptions(options);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("face_angle_lower_deg"));

  options = DetectOptions{};
  options.angle_defect_ratio = 0.5;
  status = ValidateDetectOptions(options);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("angle_defect_ratio"));

  options = DetectOptions{};
  options.edge_angle_lower_deg = 90;  // Above the upper bound of 80.
  status = ValidateDetectOptions(options);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("edge_angle_lower_deg"));

  options = DetectOptions{};
  options.face_angle_upper_deg = 180;
  EXPECT_THAT(ValidateDetectOptions(options).message(),
              HasSubstr("face_angle_upper_deg"));

  options = DetectOptions{};
  options.short_length_edges = -1;
  EXPECT_THAT(ValidateDetectOptions(options).message(),
              HasSubstr("short_length_edges"));
}

TEST(DetectOptionsTest, RejectsNonFiniteValues) {
  DetectOptions options;
  options.face_angle_ratio = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(ValidateDetectOptions(options).ok());
  options = DetectOptions{};
  options.edge_angle_upper_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ValidateDetectOptions(options).ok());
}

}  // namespace
}  // namespace ridgeline
