// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/curve_detection.h"

#include <cmath>

#include "core/curve_growing.h"
#include "core/measures.h"
#include "core/stop_token.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// Figure 7, lines 1-12, on its own: a cube's seeds grow into its 12 ridges
// (broken at the corners, where they turn by 90 degrees) and nothing else.
class CurveDetectionTest : public ::testing::Test {
 protected:
  explicit CurveDetectionTest(int n = 3)
      : mesh_(ToTriMesh(CubeMesh(n))),
        measures_(*ComputeMeasures(mesh_, {})),
        t_(ToDetectorThresholds(DetectOptions::Paper())),
        growing_(mesh_, measures_.face_angle, t_.face_angle, nullptr),
        strength_(mesh_, measures_.angle_defect, t_.angle_defect),
        features_(mesh_, no_non_manifold_) {}

  absl::Status Detect(const std::vector<int>& seeds, SecondLook* look,
                      const RunControl& control = {}) {
    const CurveInputs in{mesh_,
                         measures_.face_angle,
                         measures_.face_angle,
                         measures_.angle_defect,
                         no_crisp_,
                         t_,
                         growing_,
                         strength_,
                         nullptr};
    std::vector<StageTiming> timings;
    StageClock clock(control, timings);
    return DetectCurves(in, seeds, clock, features_, look, stats_);
  }

  const std::vector<uint8_t> no_crisp_;
  TriMesh mesh_;
  MeshMeasures measures_;
  DetectorThresholds t_;
  GrowingThresholds growing_;
  AngleDefectStrength strength_;
  std::vector<bool> no_non_manifold_;
  AssertedFeatures features_;
  DetectStats stats_;
};

TEST_F(CurveDetectionTest, CubeSeedsGrowIntoItsTwelveRidges) {
  const std::vector<int> seeds =
      SortedSeeds(mesh_, measures_.face_angle, t_.face_angle.upper_rad);
  ASSERT_EQ(seeds.size(), 36u);
  ASSERT_TRUE(Detect(seeds, nullptr).ok());
  EXPECT_EQ(features_.edges().size(), 36u);
  // A grown curve may turn at a corner (the theta_u-strong continuation);
  // breaking at the corners leaves one piece per ridge either way.
  EXPECT_GE(stats_.seeds, 1);
  EXPECT_LE(stats_.seeds, 12);
  EXPECT_EQ(stats_.subcurves, 12);
  EXPECT_EQ(stats_.dropped_short + stats_.dropped_long, 0);
  EXPECT_EQ(features_.asserted_subcurves(), 12);
  for (int e : features_.edges()) {
    EXPECT_NEAR(measures_.face_angle[e], M_PI / 2, 1e-9);
  }
}

TEST_F(CurveDetectionTest, NoSeedsNoFeatures) {
  ASSERT_TRUE(Detect({}, nullptr).ok());
  EXPECT_TRUE(features_.edges().empty());
  EXPECT_EQ(stats_.seeds, 0);
}

TEST_F(CurveDetectionTest, SecondLookCountsEveryGrownCurve) {
  SecondLook look(static_cast<int>(mesh_.n_vertices()));
  ASSERT_TRUE(
      Detect(SortedSeeds(mesh_, measures_.face_angle, t_.face_angle.upper_rad),
             &look)
          .ok());
  // Every cube corner ends pieces of three ridges; which grown curves they
  // belong to depends on how growing went round, but at least one ends
  // there.
  int corners = 0;
  for (auto v : mesh_.vertices()) {
    if (std::fabs(measures_.angle_defect[v.idx()]) > 1) {
      ++corners;
      EXPECT_GE(look.curve_ends()[v.idx()], 1);
    }
  }
  EXPECT_EQ(corners, 8);
}

}  // namespace
}  // namespace ridgeline
