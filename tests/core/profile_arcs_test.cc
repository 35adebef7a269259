// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/angles.h"
#include "core/measures.h"
#include "core/profile_circles.h"
#include "core/uniform_circles.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const double kUpper = 40 * kRadPerDeg;

// A solid of revolution round the z axis swept `sweep` degrees round it
// and cut off by two planes through the axis (a split collar's slit, a
// keyway's walls): the profile's points (radius, height), each a column of
// k + 1 vertices from angle 0 to the sweep, the interior columns of ring i
// turned by twist[i] of a step (its strip's triangles cut across the
// surface, as a CAD mesher's long ones do). The bottom and the top are
// fans from their centres on the axis, which the two cut planes' fans
// share. Ring i is vertices i (k + 1) .. i (k + 1) + k.
MeshArrays Swept(const std::vector<std::array<double, 2>>& profile,
                 const std::vector<double>& twist, int k, double sweep) {
  MeshArrays m;
  const uint32_t n = static_cast<uint32_t>(k) + 1;
  const uint32_t rings = static_cast<uint32_t>(profile.size());
  for (uint32_t i = 0; i < rings; ++i) {
    for (int j = 0; j <= k; ++j) {
      const double shift = j > 0 && j < k ? twist[i] : 0;
      const double t = sweep * kRadPerDeg * (j + shift) / k;
      m.positions.push_back({profile[i][0] * std::cos(t),
                             profile[i][0] * std::sin(t), profile[i][1]});
    }
  }
  m.positions.push_back({0, 0, profile.front()[1]});
  m.positions.push_back({0, 0, profile.back()[1]});
  const uint32_t bottom = rings * n, top = bottom + 1;
  for (uint32_t j = 0; j + 1 < n; ++j) {
    const uint32_t l = j + 1;
    m.triangles.push_back({bottom, l, j});
    m.triangles.push_back({top, (rings - 1) * n + j, (rings - 1) * n + l});
    for (uint32_t i = 0; i + 1 < rings; ++i) {
      const uint32_t a = i * n + j, b = i * n + l;
      m.triangles.push_back({a, b, b + n});
      m.triangles.push_back({a, b + n, a + n});
    }
  }
  // The cut planes, fanned from the bottom centre: at angle 0 facing away
  // from the sweep, at its end facing on.
  const uint32_t last = n - 1;
  for (uint32_t i = 0; i + 1 < rings; ++i) {
    m.triangles.push_back({bottom, i * n, (i + 1) * n});
    m.triangles.push_back({bottom, (i + 1) * n + last, i * n + last});
  }
  m.triangles.push_back({bottom, (rings - 1) * n, top});
  m.triangles.push_back({bottom, top, (rings - 1) * n + last});
  return m;
}

// The edges of ring i of a Swept mesh, ascending.
std::vector<int> Arc(const TriMesh& mesh, int i, int k) {
  std::vector<int> out;
  for (int j = 0; j < k; ++j) {
    out.push_back(EdgeBetween(mesh, i * (k + 1) + j, i * (k + 1) + j + 1));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> FoundArcs(const TriMesh& mesh, const MeshMeasures& m) {
  return CircleEdges(mesh,
                     ProfileArcs(mesh, m, m.face_angle, {}, kUpper, true));
}

// A shank (radius 4) whose taper falls in by `deg` degrees from a circle
// at height 6, swept 270 degrees and cut off square: the taper's circle is
// an open arc, its ends on the cut planes' 90-degree edges. It is one arc,
// however many chords, and no closed profile circle; split 1-to-4, both
// halves of every chord.
TEST(ProfileArcsTest, ATaperCircleCutOpenIsAnArc) {
  for (int k : {8, 18}) {
    for (double deg : {10.0, 20.0}) {
      const double t = deg * kRadPerDeg;
      const MeshArrays whole =
          Swept({{4, 0}, {4, 6}, {4 - 6 * std::sin(t), 6 + 6 * std::cos(t)}},
                {0, 0, 0.5}, k, 270);
      const TriMesh mesh = ToTriMesh(whole);
      const MeshMeasures m = ComputeMeasures(mesh, {}).value();
      EXPECT_EQ(FoundArcs(mesh, m), Arc(mesh, 1, k)) << k << " " << deg;
      EXPECT_TRUE(
          ProfileCircles(mesh, m, m.face_angle, {}, kUpper, true).empty());
      // An arc taken already (a circle's chords) is not found again.
      std::vector<uint8_t> taken(mesh.n_edges(), 0);
      for (int e : Arc(mesh, 1, k)) taken[e] = 1;
      EXPECT_TRUE(
          ProfileArcs(mesh, m, m.face_angle, taken, kUpper, true).empty());
      const SubdividedMesh x4 = MidpointSubdivide(whole);
      const TriMesh split = ToTriMesh(x4.mesh);
      const MeshMeasures ms = ComputeMeasures(split, {}).value();
      EXPECT_EQ(FoundArcs(split, ms).size(), 2 * Arc(mesh, 1, k).size())
          << k << " " << deg << " split";
    }
  }
}

// An arc of fewer than kArcMinEdges chords is too short to say it lies on
// one circle.
TEST(ProfileArcsTest, AShortArcIsNone) {
  const double t = 15 * kRadPerDeg;
  const TriMesh mesh = ToTriMesh(
      Swept({{4, 0}, {4, 6}, {4 - 6 * std::sin(t), 6 + 6 * std::cos(t)}},
            {0, 0, 0}, kArcMinEdges - 1, 270));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  EXPECT_TRUE(FoundArcs(mesh, m).empty());
}

// The same shank turning into its taper by a round of radius 2 in `cuts`
// facets, swept and cut off: each facet ring is an arc between two cone
// strips with its ends on the cut planes, but the ring beyond turns as a
// round's next facet ring does, so none is an arc.
TEST(ProfileArcsTest, ARoundsFacetRingsCutOpenAreNone) {
  for (int cuts : {2, 3, 4}) {
    for (double twist : {0.0, 0.5}) {
      std::vector<std::array<double, 2>> profile = {{4, 0}, {4, 6}};
      std::vector<double> turns = {0, 0};
      const double sweep = 30 * kRadPerDeg;
      for (int c = 1; c <= cuts; ++c) {
        const double a = sweep * c / cuts;
        profile.push_back({2 + 2 * std::cos(a), 6 + 2 * std::sin(a)});
        turns.push_back(c % 2 ? twist : 0);
      }
      profile.push_back({profile.back()[0] - 3 * std::sin(sweep),
                         profile.back()[1] + 3 * std::cos(sweep)});
      turns.push_back(0);
      const TriMesh mesh = ToTriMesh(Swept(profile, turns, 18, 270));
      const MeshMeasures m = ComputeMeasures(mesh, {}).value();
      EXPECT_TRUE(FoundArcs(mesh, m).empty())
          << cuts << " cuts, twist " << twist;
    }
  }
}

// A lead chamfer's closed rim (15 degrees off a flat end) is profile
// circles', never an arc: its walk meets itself.
TEST(ProfileArcsTest, AClosedCircleIsNoArc) {
  const int k = 32;
  const double drop = 0.5 * std::tan(15 * kRadPerDeg);
  const TriMesh mesh = ToTriMesh(SteppedDiskMesh(k, 3, 0, 3.5, -drop, -5));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  EXPECT_FALSE(ProfileCircles(mesh, m, m.face_angle, {}, kUpper, true).empty());
  EXPECT_TRUE(FoundArcs(mesh, m).empty());
}

}  // namespace
}  // namespace ridgeline
