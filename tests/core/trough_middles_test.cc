// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/trough_middles.h"

#include <cmath>
#include <set>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "gtest/gtest.h"
#include "tests/fixtures/contrast_probe.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

std::set<int> SmoothTurning(const MeshArrays& arrays, bool troughs) {
  ContrastRules rules;
  rules.trough_middles = troughs;
  return SmoothTurningEdges(arrays, rules);
}

MeshArrays Subdivided(const MeshArrays& arrays) {
  return MidpointSubdivide(arrays).mesh;
}

TEST(TroughMiddlesTest, FlattestOfThreeByTheRatioOnBothSides) {
  const std::vector<double> angle = {30, 60, 45, 40, 15, 31};
  const int chamfer[2] = {1, 2};  // 60 and 45 beside 30: a trough.
  const int bore_40[2] = {1, 3};  // 40 is within sqrt(2) of 30.
  const int fillet[2] = {4, 0};   // A fillet's end line beside: none.
  const int cylinder[2] = {5, 0};
  EXPECT_TRUE(IsTroughMiddle(angle, nullptr, 0, chamfer));
  EXPECT_FALSE(IsTroughMiddle(angle, nullptr, 0, bore_40));
  EXPECT_FALSE(IsTroughMiddle(angle, nullptr, 2, fillet));
  EXPECT_FALSE(IsTroughMiddle(angle, nullptr, 0, cylinder));
  const std::vector<uint8_t> noisy = {1, 0, 0, 0, 0, 0};
  EXPECT_FALSE(IsTroughMiddle(angle, &noisy, 0, chamfer));
}

// A tube wall's end in section, extruded 3 along z: the bore wall at x = 0,
// the outer wall at x = 1, a 31-degree rim chamfer 0.3 wide (lines of 59
// and 31 degrees; at 30 the 60-degree line sits on kSimilarRatio's edge),
// the end face 0.45 wide, a 45-degree bore chamfer 0.25 wide (two 45-degree
// lines). The 31-degree line has like lines across both faces over bands
// of about one width: a steady middle without the rule, and its two
// neighbours were flattened with it.
MeshArrays TubeEnd() {
  const double t31 = 0.3 * std::tan(31 * kRadPerDeg);
  return PrismMesh(
      {{0, 0}, {1, 0}, {1, 2 - t31}, {0.7, 2}, {0.25, 2}, {0, 1.75}}, 3.0);
}

TEST(TroughMiddlesTest, TubeEndChamfersAreKeptWholeAndSplit) {
  for (const MeshArrays& tube : {TubeEnd(), Subdivided(TubeEnd())}) {
    EXPECT_GE(SmoothTurning(tube, false).size(), 3u);
    EXPECT_TRUE(SmoothTurning(tube, true).empty());
  }
}

// A 2 x 2 block whose (2, 2) corner is rounded to radius 0.5 in `n` chords:
// the fillet's end lines fold half a step, its inner lines a whole step.
MeshArrays FilletedBlock(int n) {
  std::vector<std::array<double, 2>> profile = {{0, 0}, {2, 0}};
  for (int i = 0; i <= n; ++i) {
    const double t = 0.5 * M_PI * i / n;
    profile.push_back({1.5 + 0.5 * std::cos(t), 1.5 + 0.5 * std::sin(t)});
  }
  profile.push_back({0, 2});
  return PrismMesh(profile, 4.0);
}

TEST(TroughMiddlesTest, CylindersFilletsNutsAndRingsReadAsBefore) {
  std::vector<MeshArrays> parts;
  for (int k : {6, 8, 12, 16}) parts.push_back(PrismMesh(RegularPolygon(k), 2));
  for (int n : {3, 4, 6}) parts.push_back(FilletedBlock(n));
  parts.push_back(PrismMesh(RegularPolygon(6), 0.4));  // A hexagonal nut.
  parts.push_back(PrismMesh(  // A ring's chamfer, narrow top, chamfer.
      {{0, 0}, {0.3, 0}, {0.3, 0.9}, {0.2, 1}, {0.1, 1}, {0, 0.9}}, 1.0));
  const size_t n = parts.size();
  for (size_t i = 0; i < n; ++i) parts.push_back(Subdivided(parts[i]));
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::set<int> before = SmoothTurning(parts[i], false);
    EXPECT_EQ(SmoothTurning(parts[i], true), before) << "part " << i;
    if (i < 7 || (i >= n && i < n + 7)) {
      EXPECT_FALSE(before.empty()) << "part " << i;
    }
  }
}

}  // namespace
}  // namespace ridgeline
