// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/tangent_ends.h"

#include <array>
#include <cmath>
#include <set>
#include <vector>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "gtest/gtest.h"
#include "tests/fixtures/contrast_probe.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

std::set<int> SmoothTurning(const MeshArrays& arrays, bool tangent_ends) {
  ContrastRules rules;
  rules.trough_middles = true;
  rules.tangent_ends = tangent_ends;
  return SmoothTurningEdges(arrays, rules);
}

MeshArrays Subdivided(const MeshArrays& arrays) {
  return MidpointSubdivide(arrays).mesh;
}

// An upright 60 wide whose top corners are cut off (tests/data/cad_holdout6,
// slotted_angle): each side bends 60 degrees into a 13.9 cut, then 30 into
// the 36 top, extruded 6. The 30-degree lines have like lines across both
// faces (the other 30 across the top, the 60 across the cut, bands within
// a factor 3): a run's middles, and all four lines were flattened. A round
// of the 30-degree lines' curvature would end at the sides in lines of 8
// degrees; the 60s fold 7.2 times that, with the sides flat up to the
// 90-degree bottom beyond them. (Here 59 and 31, off kSimilarRatio's
// edge.)
MeshArrays CutUpright() {
  const double h = 50 - 12 * std::tan(31 * kRadPerDeg);
  return PrismMesh({{0, 0}, {60, 0}, {60, h}, {48, 50}, {12, 50}, {0, h}}, 6.0);
}

TEST(TangentEndsTest, CutCornersAreNoRound) {
  for (const MeshArrays& upright : {CutUpright(), Subdivided(CutUpright())}) {
    EXPECT_GE(SmoothTurning(upright, false).size(), 4u);
    EXPECT_TRUE(SmoothTurning(upright, true).empty());
  }
}

// A 2 x 2 block whose (2, 2) corner is rounded to radius `r` in `n` chords,
// extruded 4: the fillet's end lines fold half a step against the tangent
// sides, as the rule expects of a round's ends.
MeshArrays FilletedBlock(int n, double r) {
  std::vector<std::array<double, 2>> profile = {{0, 0}, {2, 0}};
  for (int i = 0; i <= n; ++i) {
    const double t = 0.5 * M_PI * i / n;
    profile.push_back({2 - r + r * std::cos(t), 2 - r + r * std::sin(t)});
  }
  profile.push_back({0, 2});
  return PrismMesh(profile, 4.0);
}

TEST(TangentEndsTest, CoarseFilletsStayRounds) {
  for (int n : {3, 4, 6}) {
    for (double r : {0.5, 1.5}) {
      for (const MeshArrays& block :
           {FilletedBlock(n, r), Subdivided(FilletedBlock(n, r))}) {
        const std::set<int> without = SmoothTurning(block, false);
        EXPECT_FALSE(without.empty()) << n << " chords, r " << r;
        EXPECT_EQ(SmoothTurning(block, true), without)
            << n << " chords, r " << r;
      }
    }
  }
}

// A 16-gon of radius 5 (a coarse cylinder, or a knob's flats) extruded 8:
// no ends at all, so nothing changes.
TEST(TangentEndsTest, ClosedRunsHaveNoEnds) {
  std::vector<std::array<double, 2>> ring;
  for (int i = 0; i < 16; ++i) {
    const double t = 2 * M_PI * i / 16;
    ring.push_back({5 * std::cos(t), 5 * std::sin(t)});
  }
  const MeshArrays cylinder = PrismMesh(ring, 8.0);
  EXPECT_EQ(SmoothTurning(cylinder, true), SmoothTurning(cylinder, false));
  EXPECT_FALSE(SmoothTurning(cylinder, true).empty());
}

}  // namespace
}  // namespace ridgeline
