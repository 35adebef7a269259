// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/profile_circles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/angles.h"
#include "core/measures.h"
#include "core/uniform_circles.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const double kUpper = 40 * kRadPerDeg;

// A closed solid of revolution round the z axis: the profile's points
// (radius, height), from the bottom's rim to the top's, each a ring of k
// vertices turned by twist[i] of a step (a ring turned half a step from
// the next cuts its strip's triangles across the surface, as a CAD
// mesher's long triangles do); the bottom and the top are fans from their
// centres (the last two vertices). Ring i is vertices i k .. i k + k - 1.
MeshArrays Revolved(const std::vector<std::array<double, 2>>& profile,
                    const std::vector<double>& twist, int k,
                    double jitter = 0) {
  MeshArrays m;
  const uint32_t n = static_cast<uint32_t>(k);
  const uint32_t rings = static_cast<uint32_t>(profile.size());
  for (uint32_t i = 0; i < rings; ++i) {
    for (int j = 0; j < k; ++j) {
      // The last ring's vertices moved round it unevenly, up to `jitter`
      // of a step: still on the surface.
      const double shift = i + 1 == rings ? jitter * std::sin(2.7 * j) : 0;
      const double t = 2 * M_PI * (j + twist[i] + shift) / k;
      m.positions.push_back({profile[i][0] * std::cos(t),
                             profile[i][0] * std::sin(t), profile[i][1]});
    }
  }
  m.positions.push_back({0, 0, profile.front()[1]});
  m.positions.push_back({0, 0, profile.back()[1]});
  const uint32_t bottom = rings * n, top = bottom + 1;
  for (uint32_t j = 0; j < n; ++j) {
    const uint32_t l = (j + 1) % n;
    m.triangles.push_back({bottom, l, j});
    m.triangles.push_back({top, (rings - 1) * n + j, (rings - 1) * n + l});
    for (uint32_t i = 0; i + 1 < rings; ++i) {
      const uint32_t a = i * n + j, b = i * n + l;
      m.triangles.push_back({a, b, b + n});
      m.triangles.push_back({a, b + n, a + n});
    }
  }
  return m;
}

// The edges of ring i of a Revolved mesh, ascending.
std::vector<int> Ring(const TriMesh& mesh, int i, int k) {
  std::vector<int> out;
  for (int j = 0; j < k; ++j) {
    out.push_back(EdgeBetween(mesh, i * k + j, i * k + (j + 1) % k));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The same ring's edges on the mesh split 1-to-4: both halves of each.
std::vector<int> SplitRing(const TriMesh& split, const SubdividedMesh& x4,
                           int i, int k) {
  std::vector<int> out;
  for (int j = 0; j < k; ++j) {
    const uint32_t a = i * k + j, b = i * k + (j + 1) % k;
    const int mid = static_cast<int>(
        x4.midpoint.at(VertexPair(std::min(a, b), std::max(a, b))));
    out.push_back(EdgeBetween(split, static_cast<int>(a), mid));
    out.push_back(EdgeBetween(split, mid, static_cast<int>(b)));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> Found(const TriMesh& mesh, const MeshMeasures& m) {
  return CircleEdges(mesh,
                     ProfileCircles(mesh, m, m.face_angle, {}, kUpper, true));
}

// A shank (radius 4) whose taper falls in by `deg` degrees from a circle
// at height 6, the taper's far ring turned half a step and its vertices
// moved round it unevenly, so that its triangles cut across it: its two
// sides' vertices lie on a cylinder and a cone meeting at `deg`, and the
// circle is one whatever its chords read. A 6-degree taper's chords read
// under 9 degrees, and the uniform walk (uniform_circles.h) does not see it.
TEST(ProfileCirclesTest, ATaperCircleIsOneWhateverItsChordsRead) {
  const int k = 20;
  for (double deg : {6.0, 7.0, 10.0, 15.0, 20.0}) {
    const double t = deg * kRadPerDeg;
    const TriMesh mesh = ToTriMesh(
        Revolved({{4, 0}, {4, 6}, {4 - 6 * std::sin(t), 6 + 6 * std::cos(t)}},
                 {0, 0, 0.5}, k, 0.4));
    const MeshMeasures m = ComputeMeasures(mesh, {}).value();
    const std::vector<int> ring = Ring(mesh, 1, k);
    EXPECT_EQ(Found(mesh, m), ring) << deg;
    if (deg < 7) {
      for (int e : ring) EXPECT_LT(m.face_angle[e], kCircleMinDeg * kRadPerDeg);
      EXPECT_TRUE(
          UniformCircleEdges(mesh, m, m.face_angle, {}, kUpper).empty());
    }
    // A circle taken already is not found again.
    std::vector<uint8_t> taken(mesh.n_edges(), 0);
    for (int e : ring) taken[e] = 1;
    EXPECT_TRUE(
        ProfileCircles(mesh, m, m.face_angle, taken, kUpper, true).empty());
  }
}

// Split 1-to-4, the taper's chords' midpoints lie off the circle (by its
// sagitta, over the walk's 0.1% of the radius), and the faces' midpoints
// off the cone: the walk and the side test look past the midpoints, which
// are line points (straight_lines.h), to the vertices the unsplit mesh has,
// and find both halves of every chord.
TEST(ProfileCirclesTest, ASplitTaperCircleIsOne) {
  const int k = 20;
  for (double deg : {6.0, 10.0, 20.0}) {
    const double t = deg * kRadPerDeg;
    const MeshArrays whole =
        Revolved({{4, 0}, {4, 6}, {4 - 6 * std::sin(t), 6 + 6 * std::cos(t)}},
                 {0, 0, 0.5}, k, 0.4);
    const SubdividedMesh x4 = MidpointSubdivide(whole);
    const TriMesh mesh = ToTriMesh(x4.mesh);
    const MeshMeasures m = ComputeMeasures(mesh, {}).value();
    EXPECT_EQ(Found(mesh, m), SplitRing(mesh, x4, 1, k)) << deg;
  }
}

// The same taper with its shank turning into it by a round of radius 2 in
// `cuts` facets: each facet ring lies between two cone strips, as the
// taper circle does, but the ring beyond turns the same way by as much or
// twice as much (a round's next facet ring), so none is a circle.
TEST(ProfileCirclesTest, ARoundsFacetRingsAreNone) {
  const int k = 24;
  for (int cuts : {2, 3, 4, 6}) {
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
      for (bool split : {false, true}) {
        const MeshArrays whole = Revolved(profile, turns, k);
        const TriMesh mesh =
            ToTriMesh(split ? MidpointSubdivide(whole).mesh : whole);
        const MeshMeasures m = ComputeMeasures(mesh, {}).value();
        EXPECT_TRUE(Found(mesh, m).empty())
            << cuts << " cuts, twist " << twist << ", split " << split;
      }
    }
  }
}

// A lead chamfer's shallow rim (15 degrees off the flat end) is one; its
// foot (75) is theta_u-strong, the paper's. Found alike by the uniform
// walk, since its chords all read 15.
TEST(ProfileCirclesTest, ALeadChamfersRimIsOne) {
  const int k = 32;
  const double drop = 0.5 * std::tan(15 * kRadPerDeg);
  const TriMesh mesh = ToTriMesh(SteppedDiskMesh(k, 3, 0, 3.5, -drop, -5));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const std::vector<int> rim = Ring(mesh, 0, k);
  EXPECT_EQ(Found(mesh, m), rim);
  EXPECT_EQ(UniformCircleEdges(mesh, m, m.face_angle, {}, kUpper), rim);
}

// Split 1-to-4, the rim's both halves of every chord; the flat end's fan
// from its first rim vertex is split into faces inside the circle.
TEST(ProfileCirclesTest, ASplitLeadChamfersRimIsOne) {
  const int k = 32;
  const double drop = 0.5 * std::tan(15 * kRadPerDeg);
  const SubdividedMesh x4 =
      MidpointSubdivide(SteppedDiskMesh(k, 3, 0, 3.5, -drop, -5));
  const TriMesh mesh = ToTriMesh(x4.mesh);
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  EXPECT_EQ(Found(mesh, m), SplitRing(mesh, x4, 0, k));
}

// A UV sphere's latitude rings, a prism's straight facet lines: none.
TEST(ProfileCirclesTest, SpheresAndPrismsHaveNone) {
  for (int rings : {8, 12, 24}) {
    const TriMesh mesh = ToTriMesh(SphereMesh(rings, 2 * rings));
    const MeshMeasures m = ComputeMeasures(mesh, {}).value();
    EXPECT_TRUE(Found(mesh, m).empty()) << rings;
  }
  const TriMesh prism = ToTriMesh(PrismMesh(RegularPolygon(12), 3));
  const MeshMeasures m = ComputeMeasures(prism, {}).value();
  EXPECT_TRUE(Found(prism, m).empty());
}

// Steep profile circles: a shaft (radius 4) with a 45-degree chamfer
// (1 mm) into its flat top, cut coarsely round (10 chords), its bottom
// ring turned half a step and its top rim's vertices moved round unevenly,
// so that the triangles cut across the shaft and the chamfer and some
// chords read under theta_u. The chamfer's rims fold 45 degrees in the
// profile, each with the other rim beyond one side and a wide face (the
// shaft, the top) on the other. With the rule both rims are circles,
// without it (a fold of theta_u or more) neither is; split 1-to-4, both
// halves of every chord of both.
TEST(ProfileCirclesTest, A45DegreeChamfersRimsAreCircles) {
  const int k = 10;
  const MeshArrays whole =
      Revolved({{4, 0}, {4, 6}, {3, 7}}, {0.5, 0, 0}, k, 0.4);
  const TriMesh mesh = ToTriMesh(whole);
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  std::vector<int> rims = Ring(mesh, 1, k), top = Ring(mesh, 2, k);
  double least = M_PI;
  for (int e : rims) least = std::min(least, m.face_angle[e]);
  EXPECT_LT(least, kUpper);
  rims.insert(rims.end(), top.begin(), top.end());
  std::sort(rims.begin(), rims.end());
  EXPECT_EQ(Found(mesh, m), rims);
  EXPECT_TRUE(ProfileCircles(mesh, m, m.face_angle, {}, kUpper, false).empty());
  const SubdividedMesh x4 = MidpointSubdivide(whole);
  const TriMesh split = ToTriMesh(x4.mesh);
  const MeshMeasures ms = ComputeMeasures(split, {}).value();
  std::vector<int> halves = SplitRing(split, x4, 1, k),
                   top_halves = SplitRing(split, x4, 2, k);
  halves.insert(halves.end(), top_halves.begin(), top_halves.end());
  std::sort(halves.begin(), halves.end());
  EXPECT_EQ(Found(split, ms), halves);
}

// A round (radius 1) from the shaft into its top (90 degrees), or over
// into a bore of radius 2 (180, a tube's rounded end), in 2, 3 or 4
// facets: a ring inside it has rings beyond both sides, a tangent ring
// the round's first full ring (folding twice as much) beyond one. None is
// a circle, steep or shallow: the 180-degree round in two facets folds 45,
// 90 and 45 degrees, and its tangent rings, at theta_u or more, are kept
// out by the first full ring alone (cut in 8 with the shaft's bottom ring
// turned half a step, some of their chords read under theta_u).
TEST(ProfileCirclesTest, ASteepRoundsFacetRingsAreNone) {
  for (int k : {8, 16})
    for (double sweep : {90.0, 180.0}) {
      for (int cuts : {2, 3, 4}) {
        for (double twist : {0.0, 0.5}) {
          std::vector<std::array<double, 2>> profile = {{4, 0}, {4, 6}};
          std::vector<double> turns = {twist, 0};
          for (int c = 1; c <= cuts; ++c) {
            const double a = sweep * kRadPerDeg * c / cuts;
            profile.push_back({3 + std::cos(a), 6 + std::sin(a)});
            turns.push_back(c % 2 ? twist : 0);
          }
          if (sweep > 90) profile.push_back({2, 3}), turns.push_back(0);
          const TriMesh mesh = ToTriMesh(Revolved(profile, turns, k));
          const MeshMeasures m = ComputeMeasures(mesh, {}).value();
          EXPECT_TRUE(Found(mesh, m).empty())
              << k << " chords, " << sweep << " degrees, " << cuts
              << " cuts, twist " << twist;
        }
      }
    }
  // The tube's end in two facets, 8 chords, only the bottom ring turned:
  // the tangent rings' chords read 39.8-45 degrees.
  const TriMesh tube = ToTriMesh(
      Revolved({{4, 0}, {4, 6}, {3, 7}, {2, 6}, {2, 3}}, {0.5, 0, 0, 0, 0}, 8));
  const MeshMeasures m = ComputeMeasures(tube, {}).value();
  EXPECT_TRUE(Found(tube, m).empty());
}

// Groove rims: a bolt's leg (radius 4, 16 chords) with a run-out groove
// (bottom radius 3.4, 1 long) whose flank rises at 30 degrees, 1.2 long,
// onto a bar strip of `bar` up to a 30-degree thread chamfer (the coarse
// U-bolt of tests/data/cad_holdout14). The groove's rim has the chamfer's
// foot beyond the bar, turning the same way by as much (as a round's next
// ring does), but the bar is more than twice as wide as the flank, and the
// flank's far ring (the groove's bottom) turns back: a circle, whole and
// split 1-to-4. A bar no wider than twice the flank could be a round's
// strip: the rim is none, as before.
TEST(ProfileCirclesTest, AGroovesRimBesideAWideBarIsOne) {
  const int k = 16;
  const double rise = 0.6 / std::tan(30 * kRadPerDeg);
  for (double bar : {9.6, 2.0}) {
    const double top = 1 + rise + bar;
    const MeshArrays whole =
        Revolved({{3.4, 0},
                  {3.4, 1},
                  {4, 1 + rise},
                  {4, top},
                  {3.6, top + 0.4 / std::tan(30 * kRadPerDeg)}},
                 {0, 0, 0, 0, 0}, k);
    const TriMesh mesh = ToTriMesh(whole);
    const MeshMeasures m = ComputeMeasures(mesh, {}).value();
    const std::vector<int> found = Found(mesh, m);
    const std::vector<int> rim = Ring(mesh, 2, k);
    for (int e : rim) {
      EXPECT_LT(m.face_angle[e], kUpper);
      EXPECT_EQ(std::binary_search(found.begin(), found.end(), e), bar > 3)
          << bar;
    }
    // The groove's bottom circle is one either way.
    const std::vector<int> bottom = Ring(mesh, 1, k);
    EXPECT_TRUE(
        std::includes(found.begin(), found.end(), bottom.begin(), bottom.end()))
        << bar;
    if (bar < 3) continue;
    const SubdividedMesh x4 = MidpointSubdivide(whole);
    const TriMesh split = ToTriMesh(x4.mesh);
    const MeshMeasures ms = ComputeMeasures(split, {}).value();
    const std::vector<int> split_found = Found(split, ms);
    const std::vector<int> halves = SplitRing(split, x4, 2, k);
    EXPECT_TRUE(std::includes(split_found.begin(), split_found.end(),
                              halves.begin(), halves.end()));
  }
}

}  // namespace
}  // namespace ridgeline
