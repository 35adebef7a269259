// Designed angles (core/url_thresholds.h, DetectOptions::Rules::
// designed_angles): an angle within kDesignedAngleTolerance under a
// threshold reaches it, so a crease designed at a threshold's angle counts
// however its float32 vertices round it; the paper's thresholds stay exact
// in Paper().

#include <set>
#include <string>
#include <utility>

#include "core/angles.h"
#include "core/detect.h"
#include "core/detect_options.h"
#include "core/edge_contrast.h"
#include "core/mesh_file_reader.h"
#include "core/url_thresholds.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

TEST(DesignedAnglesTest, ThresholdsReachDownByTheToleranceOnlyWithTheRule) {
  const DetectorThresholds on = ToDetectorThresholds(DetectOptions{});
  const double reach = 1 - kDesignedAngleTolerance;
  EXPECT_EQ(on.face_angle.reach, reach);
  EXPECT_DOUBLE_EQ(on.face_angle.upper_rad, DegToRad(40) * reach);
  EXPECT_DOUBLE_EQ(on.face_angle.lower_rad, DegToRad(5) * reach);
  EXPECT_DOUBLE_EQ(on.angle_defect.upper_rad, DegToRad(80) * reach);
  EXPECT_DOUBLE_EQ(on.edge_angle.lower_rad, DegToRad(30) * reach);
  // The ratios are no angles: unchanged.
  EXPECT_EQ(on.face_angle.ratio, 4.0);

  // Paper() is the paper's comparison exactly.
  const DetectorThresholds paper = ToDetectorThresholds(DetectOptions::Paper());
  EXPECT_EQ(paper.face_angle.reach, 1.0);
  EXPECT_EQ(paper.face_angle.upper_rad, DegToRad(40));
  EXPECT_EQ(paper.edge_angle.lower_rad, DegToRad(15));

  DetectOptions off;
  off.rules.designed_angles = false;
  const DetectorThresholds t = ToDetectorThresholds(off);
  EXPECT_EQ(t.face_angle.upper_rad, DegToRad(40));
  EXPECT_EQ(t.face_angle.Floor(kCrispMinDeg), DegToRad(kCrispMinDeg));
}

TEST(DesignedAnglesTest, AHairUnderReachesButNoMore) {
  const UrlThresholds face = ToDetectorThresholds(DetectOptions{}).face_angle;
  // taper_gib_parallel's 8-degree crease: one edge reads 7.9999985.
  EXPECT_GE(DegToRad(7.9999985), face.Floor(8));
  EXPECT_GE(DegToRad(39.9999), face.upper_rad);
  // Half a degree under is another designed angle, never the threshold's.
  EXPECT_LT(DegToRad(7.999), face.Floor(8));
  EXPECT_LT(DegToRad(39.995), face.upper_rad);
}

// The gmsh mesh of tests/data/cad_holdout6's taper gib: the 8-degree
// crease from the flat head to the falling top is four edges between two
// planes; three read 8.0000024, one 7.9999985, under the crisp floor, and
// without the rule the line is refused (its connector needs every edge
// shallow, kCrispMinDeg or more).
TEST(DesignedAnglesTest, TheGibsEightDegreeCreaseIsKeptWholeOnlyWithTheRule) {
  const auto mesh = ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) +
                                 "/cad_holdout6/taper_gib_parallel.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  // Vertex ids by first appearance in the STL (its truth file's rule).
  const std::set<std::pair<uint32_t, uint32_t>> crease = {
      {17, 19}, {19, 20}, {20, 28}, {25, 28}};
  auto kept = [&](const DetectOptions& options) {
    const auto result = DetectFeatures(*mesh, options);
    EXPECT_TRUE(result.ok()) << result.status();
    int n = 0;
    if (!result.ok()) return n;
    for (const auto& e : result->edges) n += crease.count({e.v0, e.v1});
    return n;
  };
  EXPECT_EQ(kept(DetectOptions{}), 4);
  DetectOptions off;
  off.rules.designed_angles = false;
  EXPECT_EQ(kept(off), 0);
}

}  // namespace
}  // namespace ridgeline
