// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/uniform_circles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/angles.h"
#include "core/detect.h"
#include "core/edge_contrast.h"
#include "core/local_noise.h"
#include "core/measures.h"
#include "core/mesh_file_reader.h"
#include "core/profile_circles.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

// Edges flagged smooth-turning by edge contrast, every rule on, by index.
std::vector<uint8_t> SmoothTurning(const TriMesh& mesh, const MeshMeasures& m) {
  const ContrastRules rules{true, true, true, true, true, true, true, true};
  const EdgeContrast contrast =
      ClassifyEdgeContrast(mesh, m, m.face_angle, kFace, nullptr, nullptr,
                           nullptr, rules)
          .value();
  std::vector<uint8_t> smooth(mesh.n_edges(), 0);
  for (int e : contrast.smooth_turning) smooth[e] = 1;
  return smooth;
}

// A pin of radius 3.5 in k facets with a lead chamfer 0.5 wide at `deg`
// degrees off its flat end: the end's rim folds by `deg`, the chamfer's
// foot by 90 - deg (theta_u-strong, the paper's). The rim and nothing else
// is a uniform circle, with the detector's skip or none.
TEST(UniformCirclesTest, ALeadChamfersShallowRimIsOne) {
  for (int k : {16, 32, 64}) {
    for (double deg : {10.0, 15.0, 30.0}) {
      const double drop = 0.5 * std::tan(deg * kRadPerDeg);
      const TriMesh mesh = ToTriMesh(SteppedDiskMesh(k, 3, 0, 3.5, -drop, -5));
      const MeshMeasures m = ComputeMeasures(mesh, {}).value();
      std::vector<int> rim;
      for (int i = 0; i < k; ++i)
        rim.push_back(EdgeBetween(mesh, i, (i + 1) % k));
      std::sort(rim.begin(), rim.end());
      // The chords fold a little more than the profile does.
      EXPECT_NEAR(m.face_angle[rim[0]] / kRadPerDeg, deg, 0.5);
      for (const std::vector<uint8_t>& skip :
           {std::vector<uint8_t>{}, SmoothTurning(mesh, m)}) {
        EXPECT_EQ(
            UniformCircleEdges(mesh, m, m.face_angle, skip, 40 * kRadPerDeg),
            rim)
            << k << " facets, " << deg << " degrees";
      }
    }
  }
}

// The rim as a loop: each halfedge leaves where the one before arrives,
// and CircleSteps goes round it either way, from the rim only.
TEST(UniformCirclesTest, CircleStepsGoRoundTheRimBothWays) {
  const int k = 16;
  const TriMesh mesh = ToTriMesh(SteppedDiskMesh(k, 3, 0, 3.5, -0.1, -5));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const std::vector<std::vector<int>> loops =
      UniformCircles(mesh, m, m.face_angle, {}, 40 * kRadPerDeg);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), static_cast<size_t>(k));
  const CircleSteps steps(mesh, loops);
  for (size_t i = 0; i < loops[0].size(); ++i) {
    const TriMesh::HalfedgeHandle h(loops[0][i]);
    const TriMesh::HalfedgeHandle g(loops[0][(i + 1) % k]);
    EXPECT_EQ(mesh.to_vertex_handle(h), mesh.from_vertex_handle(g));
    EXPECT_EQ(steps.Next(h.idx()), g.idx());
    EXPECT_EQ(steps.Next(mesh.opposite_halfedge_handle(g).idx()),
              mesh.opposite_halfedge_handle(h).idx());
  }
  // The chamfer's foot (ring k..2k-1, theta_u-strong) is no chord of it.
  const int foot = EdgeBetween(mesh, k, k + 1);
  ASSERT_GE(foot, 0);
  for (int side : {0, 1}) {
    EXPECT_EQ(
        steps.Next(mesh.halfedge_handle(TriMesh::EdgeHandle(foot), side).idx()),
        -1);
  }
  EXPECT_TRUE(CircleSteps(mesh, {}).empty());
}

// LocalNoise may read some chords of a circle noisy: a circle half of
// whose chords are is still one, a circle with more is not, and a
// smooth-turning chord is never one.
// Started from WalkStarts' edges only, the walks find the same loops: the
// list holds every edge a walk may start from. Without the rim's edges in
// it, no walk starts and nothing is found (so the list is what is read).
TEST(UniformCirclesTest, SharedStartsFindTheSameLoops) {
  const TriMesh mesh = ToTriMesh(SteppedDiskMesh(16, 3, 0, 3.5, -0.1, -5));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const double upper = 40 * kRadPerDeg;
  const std::vector<int> starts =
      WalkStarts(m.face_angle,
                 std::min(kCircleMinDeg, kProfileStartDeg) * kRadPerDeg, upper);
  // Read among a list holding them all (local noise's not-flat edges),
  // the same starts.
  std::vector<int> not_flat;
  for (int e = 0; e < static_cast<int>(m.face_angle.size()); ++e) {
    if (!(m.face_angle[e] < DegToRad(kNoiseFlatDeg))) not_flat.push_back(e);
  }
  ASSERT_LT(not_flat.size(), m.face_angle.size());
  EXPECT_EQ(WalkStarts(m.face_angle,
                       std::min(kCircleMinDeg, kProfileStartDeg) * kRadPerDeg,
                       upper, &not_flat),
            starts);
  const std::vector<std::vector<int>> all =
      UniformCircles(mesh, m, m.face_angle, {}, upper);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(UniformCircles(mesh, m, m.face_angle, {}, upper, true, &starts),
            all);
  EXPECT_EQ(ProfileCircles(mesh, m, m.face_angle, {}, upper, true, &starts),
            ProfileCircles(mesh, m, m.face_angle, {}, upper, true));
  EXPECT_EQ(ProfileArcs(mesh, m, m.face_angle, {}, upper, true, &starts),
            ProfileArcs(mesh, m, m.face_angle, {}, upper, true));
  const std::vector<int> none;
  EXPECT_TRUE(
      UniformCircles(mesh, m, m.face_angle, {}, upper, true, &none).empty());
}

TEST(UniformCirclesTest, AtMostHalfTheChordsMayBeNoisy) {
  const int k = 16;
  const TriMesh mesh = ToTriMesh(SteppedDiskMesh(k, 3, 0, 3.5, -0.1, -5));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  auto found_with = [&](int noisy, uint8_t value) {
    std::vector<uint8_t> skip(mesh.n_edges(), 0);
    for (int i = 0; i < noisy; ++i)
      skip[EdgeBetween(mesh, i, (i + 1) % k)] = value;
    return UniformCircleEdges(mesh, m, m.face_angle, skip, 40 * kRadPerDeg)
        .size();
  };
  EXPECT_EQ(found_with(k / 2, kCircleNoisy), static_cast<size_t>(k));
  EXPECT_EQ(found_with(k / 2 + 1, kCircleNoisy), 0u);
  EXPECT_EQ(found_with(1, kCircleNoCrease), 0u);
}

// A UV sphere's latitude rings are closed circles folding alike, each
// beside rings as steep: smooth-turning, which the detector skips, so
// none is a uniform circle.
TEST(UniformCirclesTest, ASpheresRingsAreFacetRuns) {
  for (int rings : {8, 12}) {
    const TriMesh mesh = ToTriMesh(SphereMesh(rings, 2 * rings));
    const MeshMeasures m = ComputeMeasures(mesh, {}).value();
    EXPECT_TRUE(UniformCircleEdges(mesh, m, m.face_angle,
                                   SmoothTurning(mesh, m), 40 * kRadPerDeg)
                    .empty())
        << rings;
  }
}

// A coarse cylinder's rims fold 90 degrees (the paper's, not this rule's),
// and its facet lines are straight, no circle.
TEST(UniformCirclesTest, APrismHasNone) {
  const TriMesh mesh = ToTriMesh(PrismMesh(RegularPolygon(12), 3));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  EXPECT_TRUE(
      UniformCircleEdges(mesh, m, m.face_angle, {}, 40 * kRadPerDeg).empty());
}

// A button head (a cylinder of radius 7, a dome on it meeting its rim at
// 31.7 degrees, a flat top at the dome's end) whose dome is cut into three
// equal strips, as a coarse export cuts it: its two inner rings (profile
// rings 3 and 4) fold alike, 12.6 degrees, each one strip from the other,
// the strip wider than a chord (so no two-chord round by width).
std::vector<std::array<double, 2>> ButtonHeadProfile() {
  const double a = (90 - 31.7) * kRadPerDeg, step = 12.6 * kRadPerDeg;
  const double big = 7 / std::sin(a), centre = 0.5 - big * std::cos(a);
  std::vector<std::array<double, 2>> p = {{0, -5}, {7, -5}};
  for (int i = 0; i <= 3; ++i) {
    const double phi = a - i * step;
    p.push_back({big * std::sin(phi), centre + big * std::cos(phi)});
  }
  p.push_back({0, p.back()[1]});
  return p;
}

// The edges of rings `rings` of a RevolvedMesh in `segments` sectors,
// ascending.
std::vector<int> Rings(const TriMesh& mesh, std::vector<int> rings,
                       int segments) {
  std::vector<int> out;
  for (int ring : rings) {
    for (int s = 0; s < segments; ++s) {
      out.push_back(
          EdgeBetween(mesh, 1 + (ring - 1) * segments + s,
                      1 + (ring - 1) * segments + (s + 1) % segments));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// When the detector reads the inner ring as no crease (local noise flags
// it, as on cad_holdout12's coarse button head), the outer ring's like
// neighbour one strip across is a round's next facet ring: no circle with
// next_rings, a circle without (the rule is what drops it). The rim's
// crease and the top's (each under theta_u, beside no like ring) are
// circles either way.
TEST(UniformCirclesTest, ADomesFirstRingBesideItsNextFacetRingIsNone) {
  const int k = 22;
  const TriMesh mesh = ToTriMesh(RevolvedMesh(ButtonHeadProfile(), k));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const std::vector<int> outer = Rings(mesh, {3}, k),
                         inner = Rings(mesh, {4}, k);
  EXPECT_NEAR(m.face_angle[outer[0]] / kRadPerDeg, 12.6, 0.5);
  EXPECT_NEAR(m.face_angle[inner[0]] / kRadPerDeg, 12.6, 0.5);
  std::vector<uint8_t> skip(mesh.n_edges(), 0);
  for (int e : inner) skip[e] = kCircleNoisy;
  auto found = [&](bool next_rings) {
    return UniformCircleEdges(mesh, m, m.face_angle, skip, 40 * kRadPerDeg,
                              next_rings);
  };
  EXPECT_EQ(found(false), Rings(mesh, {2, 3, 5}, k));
  EXPECT_EQ(found(true), Rings(mesh, {2, 5}, k));
  // A clean inner ring is no facet line to the detector: both rings stay
  // circles (what tells a round's ring from a like crease here is the
  // detector's reading of the neighbour, which this rule only reads).
  std::fill(skip.begin(), skip.end(), 0);
  EXPECT_EQ(found(true), Rings(mesh, {2, 3, 4, 5}, k));
}

// The same on cad_holdout12's coarse button head, end to end: with the rule
// the 22 chords of the dome's false ring (r 5.9) are no feature, and every
// other feature edge stays.
TEST(UniformCirclesTest, TheCoarseButtonHeadsDomeIsOnePatch) {
  const auto mesh = ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) +
                                 "/cad_holdout12/button_head_screw_coarse.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  DetectOptions off;
  off.rules.next_facet_rings = false;
  const auto with = DetectFeatures(*mesh, DetectOptions{});
  const auto without = DetectFeatures(*mesh, off);
  ASSERT_TRUE(with.ok() && without.ok());
  auto edges = [](const DetectionResult& r) {
    std::vector<std::pair<uint32_t, uint32_t>> out;
    for (const auto& e : r.edges) out.emplace_back(e.v0, e.v1);
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto a = edges(*with), b = edges(*without);
  EXPECT_EQ(a.size() + 22, b.size());
  EXPECT_TRUE(std::includes(b.begin(), b.end(), a.begin(), a.end()));
}

}  // namespace
}  // namespace ridgeline
