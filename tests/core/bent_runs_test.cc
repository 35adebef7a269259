// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/bent_runs.h"

#include <array>
#include <cmath>
#include <cstdint>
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

std::set<int> SmoothTurning(const MeshArrays& arrays, bool bent_runs) {
  ContrastRules rules;
  rules.trough_middles = true;
  rules.tangent_ends = true;
  rules.overfolded_runs = true;
  rules.bent_runs = bent_runs;
  return SmoothTurningEdges(arrays, rules);
}

// A closed ring of radius 10 about z whose section is a regular polygon of
// `sides` corners on a circle of radius `r` (a hexagon 5 across flats for
// r = 2.887), cut into `steps` equal steps round the ring: a revolved
// polygon, or a torus cut `sides` times round its tube.
MeshArrays PolygonRing(int sides, double r, int steps) {
  MeshArrays m;
  for (int i = 0; i < steps; ++i) {
    const double t = 2 * M_PI * i / steps;
    for (int j = 0; j < sides; ++j) {
      const double p = 2 * M_PI * j / sides;
      const double radial = 10 + r * std::cos(p);
      m.positions.push_back(
          {radial * std::cos(t), radial * std::sin(t), r * std::sin(p)});
    }
  }
  auto at = [&](int i, int j) {
    return static_cast<uint32_t>((i % steps) * sides + j % sides);
  };
  for (int i = 0; i < steps; ++i) {
    for (int j = 0; j < sides; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return m;
}

TEST(BentRunsTest, BentHexagonsCornersAreNoFacetLines) {
  // A hex key's bend: 60-degree corners, 5 degrees a step along (the
  // fine10 export's steps), 0.002-0.005 off the arc against 0.39 across.
  const MeshArrays ring = PolygonRing(6, 2.887, 72);
  for (const MeshArrays& m : {ring, MidpointSubdivide(ring).mesh}) {
    EXPECT_GE(SmoothTurning(m, false).size(), 6u * 72u);
    EXPECT_TRUE(SmoothTurning(m, true).empty());
  }
}

TEST(BentRunsTest, ToriCutByOneToleranceStaySmooth) {
  // Cut alike both ways (an angle tolerance): 60 round the tube, 30 along.
  const std::set<int> alike = SmoothTurning(PolygonRing(6, 2.887, 12), true);
  EXPECT_GE(alike.size(), 6u * 12u);
  EXPECT_EQ(alike, SmoothTurning(PolygonRing(6, 2.887, 12), false));
  // A thin tube cut by a chord tolerance of 0.1 alone: 45 degrees round
  // the tube (r 1.31) and about 16 along (radius 11.3 outside).
  const std::set<int> thin = SmoothTurning(PolygonRing(8, 1.31, 24), true);
  EXPECT_FALSE(thin.empty());
  EXPECT_EQ(thin, SmoothTurning(PolygonRing(8, 1.31, 24), false));
}

TEST(BentRunsTest, StraightHexagonalBarStaysACylinder) {
  // A straight bar's lines are cut along where their ends fall, at no
  // tolerance: read as a 6-facet cylinder, as before (docs/DETECTOR.md).
  std::vector<std::array<double, 2>> hexagon;
  for (int j = 0; j < 6; ++j) {
    hexagon.push_back(
        {2.887 * std::cos(M_PI * j / 3), 2.887 * std::sin(M_PI * j / 3)});
  }
  const MeshArrays bar = PrismMesh(hexagon, 30.0);
  const std::set<int> cylinder = SmoothTurning(bar, true);
  EXPECT_EQ(cylinder.size(), 6u);
  EXPECT_EQ(cylinder, SmoothTurning(bar, false));
}

}  // namespace
}  // namespace ridgeline
