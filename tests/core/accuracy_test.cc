// Issue 3's targets, with DEFAULT options over the whole fixture suite
// (tests/fixtures/accuracy_suite.h): edge F1 >= 0.98 over the CAD suite
// (analytic fixtures, the same with 5% noise, the ABC models), the numbers
// of 1- and 0-features (by rank) exactly right on >= 90% of cases, and no
// feature edge beyond the boundary on any smooth control. Labelled
// `accuracy` in CTest. The table it prints is the one ridgeline-accuracy
// prints.

#include <iostream>

#include "core/detect_options.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/accuracy_suite.h"

namespace ridgeline {
namespace {

class AccuracyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto suite = BuildAccuracySuite(RIDGELINE_TEST_DATA_DIR);
    ASSERT_TRUE(suite.ok()) << suite.status();
    report_ = new SuiteReport(RunAccuracySuite(*suite, DetectOptions{}));
    PrintAccuracyReport(*report_, std::cout);
  }
  static void TearDownTestSuite() {
    delete report_;
    report_ = nullptr;
  }
  static SuiteReport* report_;
};

SuiteReport* AccuracyTest::report_ = nullptr;

TEST_F(AccuracyTest, EveryCaseRuns) {
  for (const CaseResult& r : report_->cases) {
    EXPECT_TRUE(r.status.ok()) << r.name << ": " << r.status;
  }
}

// Issue 3's target: F1 >= 0.98 both pooled over every CAD edge and as the
// mean over cases. With the default noise seed the suite reads 0.984 pooled
// and 0.992 mean; seeds 1-5 give 0.981-0.983 pooled (`ridgeline-accuracy
// --noise_seed=N`), so the margin is small but not luck.
TEST_F(AccuracyTest, CadEdgeF1) {
  const SuiteSummary& s = report_->summary;
  EXPECT_GE(s.cad_macro_f1, 0.98);
  EXPECT_GE(s.cad_pooled.F1(), 0.98);
}

TEST_F(AccuracyTest, TopologyExactOnNinetyPercentOfCases) {
  const SuiteSummary& s = report_->summary;
  EXPECT_GE(s.topology_exact, 0.9 * s.scored_cases)
      << s.topology_exact << " of " << s.scored_cases;
}

TEST_F(AccuracyTest, NoFalseEdgesOnSmoothControls) {
  for (const CaseResult& r : report_->cases) {
    if (r.group != CaseGroup::kSmooth) continue;
    EXPECT_EQ(r.score.edges.false_positives, 0) << r.name;
    EXPECT_EQ(r.score.edges.false_negatives, 0) << r.name << " (boundary)";
  }
}

TEST_F(AccuracyTest, ClearlyBetterThanTheBestSingleThreshold) {
  const SuiteSummary& s = report_->summary;
  EXPECT_GT(s.cad_pooled.F1(), s.baseline_cad_pooled.F1());
  EXPECT_GT(s.topology_exact, s.baseline_topology_exact);
}

}  // namespace
}  // namespace ridgeline
