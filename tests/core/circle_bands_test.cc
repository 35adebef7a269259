// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/circle_bands.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include "core/angles.h"
#include "core/detect.h"
#include "core/measures.h"
#include "core/profile_circles.h"
#include "core/uniform_circles.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// A closed solid of revolution round the z axis: profile point i (radius,
// height) a ring of count[i] vertices starting at angle twist[i] of its
// step, each strip between two rings cut into triangles by always
// advancing the ring whose next vertex is nearer round the axis (as a
// mesher joins two rims of different chord counts), the bottom and the
// top fans from their centres.
struct RevolvedRings {
  MeshArrays arrays;
  std::vector<uint32_t> first;  // Ring i's first vertex.
  std::vector<int> count;

  RevolvedRings(const std::vector<std::array<double, 2>>& profile,
                const std::vector<int>& counts,
                const std::vector<double>& twist)
      : count(counts) {
    std::vector<std::vector<double>> angle(profile.size());
    for (size_t i = 0; i < profile.size(); ++i) {
      first.push_back(static_cast<uint32_t>(arrays.positions.size()));
      for (int j = 0; j < count[i]; ++j) {
        const double t = 2 * M_PI * (j + twist[i]) / count[i];
        angle[i].push_back(t);
        arrays.positions.push_back({profile[i][0] * std::cos(t),
                                    profile[i][0] * std::sin(t),
                                    profile[i][1]});
      }
    }
    const uint32_t bottom = static_cast<uint32_t>(arrays.positions.size());
    arrays.positions.push_back({0, 0, profile.front()[1]});
    arrays.positions.push_back({0, 0, profile.back()[1]});
    const size_t last = profile.size() - 1;
    for (int j = 0; j < count[0]; ++j) {
      arrays.triangles.push_back({bottom, At(0, j + 1), At(0, j)});
    }
    for (int j = 0; j < count[last]; ++j) {
      arrays.triangles.push_back({bottom + 1, At(last, j), At(last, j + 1)});
    }
    for (size_t i = 0; i < last; ++i) {
      int a = 0, b = 0;
      while (a < count[i] || b < count[i + 1]) {
        const double na = a < count[i]
                              ? angle[i][0] + 2 * M_PI * (a + 1) / count[i]
                              : INFINITY;
        const double nb =
            b < count[i + 1]
                ? angle[i + 1][0] + 2 * M_PI * (b + 1) / count[i + 1]
                : INFINITY;
        if (na <= nb) {
          arrays.triangles.push_back({At(i, a), At(i, a + 1), At(i + 1, b)});
          ++a;
        } else {
          arrays.triangles.push_back(
              {At(i, a), At(i + 1, b + 1), At(i + 1, b)});
          ++b;
        }
      }
    }
  }
  uint32_t At(size_t i, int j) const {
    return first[i] + static_cast<uint32_t>(j % count[i]);
  }
  // Ring i as halfedge indices in walk order, as the circle walks give it.
  std::vector<int> Loop(const TriMesh& mesh, size_t i) const {
    std::vector<int> out;
    for (int j = 0; j < count[i]; ++j) {
      out.push_back(mesh.find_halfedge(TriMesh::VertexHandle(At(i, j)),
                                       TriMesh::VertexHandle(At(i, j + 1)))
                        .idx());
    }
    return out;
  }
  // The edges from ring i to ring i + 1, ascending.
  std::vector<int> Strip(const TriMesh& mesh, size_t i) const {
    std::vector<int> out;
    for (auto e : mesh.edges()) {
      const int a = mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx();
      const int b = mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)).idx();
      const auto ring = [&](int v) {
        for (size_t r = 0; r < count.size(); ++r) {
          if (v >= static_cast<int>(first[r]) &&
              v < static_cast<int>(first[r]) + count[r]) {
            return static_cast<int>(r);
          }
        }
        return -1;
      };
      const int ra = ring(a), rb = ring(b);
      if (std::min(ra, rb) == static_cast<int>(i) &&
          std::max(ra, rb) == static_cast<int>(i) + 1) {
        out.push_back(e.idx());
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }
};

// A flange's rim as cad_holdout's coarse pulley has it: the bottom face
// (radius 27), a 45-degree chamfer out to the rim's cylinder (radius 28,
// 3 high), the top; the chamfer's two rims cut into 13 and 14 chords, the
// top's into 15 (odd counts: an even fan's centre is looked past).
RevolvedRings Flange() {
  return RevolvedRings({{27, 0}, {28, 1}, {28, 4}}, {13, 14, 15},
                       {0, 0.5, 0.5});
}

// The chamfer's strip (every edge from one rim to the other) is the band
// of the two rims; given one rim only, nothing is.
TEST(CircleBandsTest, TheStripBetweenTwoRimsIsItsBand) {
  const RevolvedRings f = Flange();
  const TriMesh mesh = ToTriMesh(f.arrays);
  EXPECT_EQ(CircleBandEdges(mesh, {f.Loop(mesh, 0), f.Loop(mesh, 1)}),
            f.Strip(mesh, 0));
  EXPECT_TRUE(CircleBandEdges(mesh, {f.Loop(mesh, 1)}).empty());
  // Two circles with a ring of vertices between them bound no one band.
  EXPECT_TRUE(
      CircleBandEdges(mesh, {f.Loop(mesh, 0), f.Loop(mesh, 2)}).empty());
  // The cylinder's strip between its two rims is a band too.
  EXPECT_EQ(CircleBandEdges(mesh, {f.Loop(mesh, 1), f.Loop(mesh, 2)}),
            f.Strip(mesh, 1));
}

// Two circles of one strip that are not coaxial (the upper rim moved off
// the axis): no frustum holds both, and nothing is taken.
TEST(CircleBandsTest, CirclesOffOneAxisBoundNoBand) {
  RevolvedRings f = Flange();
  for (int j = 0; j < f.count[1]; ++j) f.arrays.positions[f.At(1, j)][0] += 0.5;
  const TriMesh mesh = ToTriMesh(f.arrays);
  EXPECT_TRUE(
      CircleBandEdges(mesh, {f.Loop(mesh, 0), f.Loop(mesh, 1)}).empty());
}

// The flange's chamfer rims read under theta_u, and beyond the upper
// rim's cylinder the top's 90-degree edge folds twice the rim's fold, one
// face across, as a round's first full ring does beyond its tangent ring;
// but there the twice-turning side is the round's narrow chord, here the
// wide face, the narrow side the chamfer, its other rim folding alike
// (steep profile circles, profile_circles.h): both rims are circles.
TEST(CircleBandsTest, TheFlangesRimsAreSteepProfileCircles) {
  const RevolvedRings f = Flange();
  const TriMesh mesh = ToTriMesh(f.arrays);
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const std::vector<int> found = CircleEdges(
      mesh, ProfileCircles(mesh, m, m.face_angle, {}, 40 * kRadPerDeg, true));
  for (size_t ring : {0u, 1u}) {
    double least = M_PI;
    for (int h : f.Loop(mesh, ring)) {
      least = std::min(least, m.face_angle[h / 2]);

      EXPECT_TRUE(std::binary_search(found.begin(), found.end(), h / 2))
          << "ring " << ring;
    }
    EXPECT_LT(least, 40 * kRadPerDeg) << "ring " << ring;
  }
}

// Split 1-to-4, the rims' loops (as profile circles walks them, through
// their chords' midpoints) still bound the band: both halves of every
// strip edge are taken, and no rim's half-chord.
TEST(CircleBandsTest, ASplitStripIsItsBand) {
  const RevolvedRings f = Flange();
  const SubdividedMesh x4 = MidpointSubdivide(f.arrays);
  const TriMesh split = ToTriMesh(x4.mesh);
  const MeshMeasures m = ComputeMeasures(split, {}).value();
  const auto loops =
      ProfileCircles(split, m, m.face_angle, {}, 40 * kRadPerDeg, true);
  const std::vector<int> band = CircleBandEdges(split, loops);
  const TriMesh mesh = ToTriMesh(f.arrays);
  for (int e : f.Strip(mesh, 0)) {
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const uint32_t a = mesh.from_vertex_handle(h).idx();
    const uint32_t b = mesh.to_vertex_handle(h).idx();
    const int mid = static_cast<int>(
        x4.midpoint.at(VertexPair(std::min(a, b), std::max(a, b))));
    for (int half : {EdgeBetween(split, static_cast<int>(a), mid),
                     EdgeBetween(split, mid, static_cast<int>(b))}) {
      EXPECT_TRUE(std::binary_search(band.begin(), band.end(), half));
    }
  }
  for (int e : CircleEdges(split, loops)) {
    EXPECT_FALSE(std::binary_search(band.begin(), band.end(), e));
  }
}

// The whole detector on the flange: the chamfer's strip edges fold up to
// 60 degrees where the 13 and 14 chords cross, and with the rims found
// they would join them as rungs; with the rule no strip edge is a feature,
// and both rims still are.
TEST(CircleBandsTest, TheDetectorKeepsTheRimsAndNotTheirRungs) {
  const RevolvedRings f = Flange();
  const TriMesh mesh = ToTriMesh(f.arrays);
  const std::vector<int> strip = f.Strip(mesh, 0);
  const auto found = [&](const DetectOptions& options) {
    const auto result = DetectFeatures(f.arrays, options);
    EXPECT_TRUE(result.ok()) << result.status();
    std::set<int> edges;
    for (const FeatureEdge& e : result->edges) {
      edges.insert(
          EdgeBetween(mesh, static_cast<int>(e.v0), static_cast<int>(e.v1)));
    }
    int rungs = 0, rims = 0;
    for (int e : strip) rungs += edges.count(e);
    for (size_t r : {0u, 1u}) {
      for (int h : f.Loop(mesh, r)) rims += edges.count(h / 2);
    }
    return std::array<int, 2>{rungs, rims};
  };
  DetectOptions on;
  EXPECT_EQ(found(on), (std::array<int, 2>{0, 27}));
  DetectOptions off;
  off.rules.circle_bands = false;
  EXPECT_GT(found(off)[0], 0);
}

}  // namespace
}  // namespace ridgeline
