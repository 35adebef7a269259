// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/noise_amplitude.h"

#include <cstdint>
#include <iostream>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/line_smoothing.h"
#include "core/local_noise.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"
#include "tests/fixtures/noise_seeds.h"

namespace ridgeline {
namespace {

TEST(NoiseScaledCrispFloorTest, BetweenTheCleanAndTheFivePercentFloors) {
  const double deg = kRadPerDeg;
  EXPECT_DOUBLE_EQ(NoiseScaledCrispFloor(0, 0), kCrispMinDeg * deg);
  EXPECT_DOUBLE_EQ(NoiseScaledCrispFloor(1 * deg, 0.5 * deg),
                   kCrispMinDeg * deg);
  EXPECT_DOUBLE_EQ(NoiseScaledCrispFloor(0.5 * deg, 3 * deg),
                   kAmplitudeFloorFactor * 3 * deg);
  EXPECT_DOUBLE_EQ(NoiseScaledCrispFloor(6 * deg, 1 * deg),
                   kNoisyCrispMinDeg * deg);
}

TEST(NoiseAmplitudesTest, CleanPlanesAndCreasesReadNone) {
  const TriMesh mesh = ToTriMesh(CubeMesh(8));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  NoiseAmplitudes amplitudes(mesh, m.face_angle);
  // The cube's 90-degree edges are features, not noise; its faces are flat.
  for (int v = 0; v < static_cast<int>(mesh.n_vertices()); ++v) {
    EXPECT_EQ(amplitudes.At(v), 0) << v;
  }
}

// The plate with a hole under the suite's noise (each vertex moved by a
// fixed fraction of its edge length, either way along its normal). At 3%
// and 5% the floor is the fixed one at nearly every vertex whose own star the
// noise left flat (a vertex and its neighbours moved alike: where the
// median of one star let a facet line of the hole through) and nearly
// everywhere else; at 1% it is lower on most of the plate. Not everywhere:
// the hole's 64 facet lines bend 5.6 degrees each, and a wall that faceted
// keeps the fixed floor.
TEST(NoiseAmplitudesTest, ReadTheNoiseWhereAStarIsFlat) {
  const Fixture clean = PlateWithHole(64);
  const double fixed = kNoisyCrispMinDeg * kRadPerDeg;
  int flat_stars = 0, flat_fixed = 0;
  int fixed_at[2] = {0, 0};  // Vertices with the fixed floor at 1%, at 3-5%.
  int vertices[2] = {0, 0};
  for (uint64_t seed : kNoiseSeeds) {
    for (double fraction : {0.01, 0.03, 0.05}) {
      const Fixture f = WithNormalNoise(clean, fraction, seed);
      const TriMesh mesh = ToTriMesh(f.mesh);
      const MeshMeasures m = ComputeMeasures(mesh, {}).value();
      NoiseAmplitudes amplitudes(mesh, m.face_angle);
      const int k = fraction < 0.02 ? 0 : 1;
      for (int v = 0; v < static_cast<int>(mesh.n_vertices()); ++v) {
        const double a = amplitudes.At(v);
        const bool at_fixed = NoiseScaledCrispFloor(a, a) == fixed;
        fixed_at[k] += at_fixed;
        ++vertices[k];
        if (k == 1 && LocalMedianAngle(mesh, m.face_angle, v) == 0) {
          ++flat_stars;
          flat_fixed += at_fixed;
        }
      }
    }
  }
  EXPECT_GT(flat_stars, 0);
  EXPECT_GT(flat_fixed, 0.9 * flat_stars);
  std::cout << "flat stars at 3-5%: " << flat_stars << ", " << flat_fixed
            << " with the fixed floor\n";
  std::cout << "fixed floor at 1%: " << fixed_at[0] << " of " << vertices[0]
            << "; at 3-5%: " << fixed_at[1] << " of " << vertices[1] << "\n";
  EXPECT_LT(fixed_at[0], 0.2 * vertices[0]);
  EXPECT_GT(fixed_at[1], 0.95 * vertices[1]);
}

}  // namespace
}  // namespace ridgeline
