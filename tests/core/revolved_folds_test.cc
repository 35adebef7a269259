// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/revolved_folds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/angles.h"
#include "core/detect.h"
#include "core/mesh_file_reader.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr double kUpper = 40 * kRadPerDeg;
constexpr int kAround = 14;

// A ring of the profile: height, radius, and whether its vertices sit
// half a step round from the others' (a staggered row, as gmsh puts one
// between two rims).
struct Ring {
  double h, r;
  bool staggered;
};

// A surface of revolution about z through the rings, kAround vertices each,
// rings joined in order by strips of triangles.
MeshArrays Revolved(const std::vector<Ring>& rings) {
  MeshArrays m;
  for (const Ring& ring : rings) {
    for (int i = 0; i < kAround; ++i) {
      const double a = 2 * M_PI * (i + (ring.staggered ? 0.5 : 0)) / kAround;
      m.positions.push_back(
          {ring.r * std::cos(a), ring.r * std::sin(a), ring.h});
    }
  }
  auto at = [&](size_t k, int i) {
    return static_cast<uint32_t>(k * kAround + (i % kAround));
  };
  for (size_t k = 0; k + 1 < rings.size(); ++k) {
    for (int i = 0; i < kAround; ++i) {
      m.triangles.push_back({at(k, i), at(k, i + 1), at(k + 1, i + 1)});
      m.triangles.push_back({at(k, i), at(k + 1, i + 1), at(k + 1, i)});
    }
  }
  return m;
}

struct Judged {
  std::vector<int> band;   // Edges of 8 degrees up to kUpper between the rims.
  std::vector<int> folds;  // RevolvedFoldEdges of them.
};

// The band's edges (both ends at heights strictly inside (lo, hi), or one
// end inside and the other on a rim) judged as if all were crisp.
Judged Judge(const MeshArrays& arrays, double lo, double hi) {
  const TriMesh mesh = ToTriMesh(arrays);
  const MeshMeasures measures = ComputeMeasures(mesh, {}).value();
  Judged j;
  for (auto e : mesh.edges()) {
    const double z0 = mesh.point(e.v0())[2], z1 = mesh.point(e.v1())[2];
    const double a = measures.face_angle[e.idx()];
    const bool inside = std::min(z0, z1) >= lo && std::max(z0, z1) <= hi &&
                        !(z0 == z1 && (z0 == lo || z0 == hi));
    if (inside && a >= 8 * kRadPerDeg && a < kUpper) j.band.push_back(e.idx());
  }
  j.folds =
      RevolvedFoldEdges(mesh, measures, measures.face_angle, kUpper, j.band);
  return j;
}

// chamfered_lug_graded's bore: a flat top (z = 0) to r 5.8, a 0.8 mm
// chamfer cone down to the r 5 bore with a staggered row between, and the
// bore. The rims fold 45 degrees; the chamfer's facets fold 8-20 between
// them, and every vertex of the band lies on the cone.
TEST(RevolvedFoldsTest, ChamferConeFacetFoldsAreFolds) {
  const Judged j = Judge(Revolved({{0, 8, false},
                                   {0, 5.8, false},
                                   {0.47, 5.33, true},
                                   {0.8, 5.0, false},
                                   {5, 5.0, false}}),
                         0, 0.8);
  ASSERT_GE(j.band.size(), static_cast<size_t>(kAround));
  EXPECT_EQ(j.folds, j.band);
}

// A true shallow circle: two coaxial cones meeting at 10 degrees at the
// middle ring. Each band takes in both cones, whose profile is two lines,
// so no edge is a fold; with the cones at one slope (no crease) they are.
TEST(RevolvedFoldsTest, ShallowCircleBetweenTwoConesIsNot) {
  auto cones = [](double kink_deg) {
    const double a = 45 * kRadPerDeg, b = (45 + kink_deg) * kRadPerDeg;
    const double h1 = 0.6 * std::sin(a), r1 = 5.8 - 0.6 * std::cos(a);
    return Revolved({{0, 8, false},
                     {0, 5.8, false},
                     {h1, r1, false},
                     {h1 + 0.6 * std::sin(b), r1 - 0.6 * std::cos(b), true},
                     {h1 + 3, r1 - 0.6 * std::cos(b), false}});
  };
  const double top =
      0.6 * std::sin(45 * kRadPerDeg) + 0.6 * std::sin(55 * kRadPerDeg);
  const Judged crease = Judge(cones(10), 0, top);
  ASSERT_FALSE(crease.band.empty());
  EXPECT_TRUE(crease.folds.empty());
  const Judged smooth = Judge(cones(0), 0, 2 * 0.6 * std::sin(45 * kRadPerDeg));
  ASSERT_FALSE(smooth.band.empty());
  EXPECT_EQ(smooth.folds, smooth.band);
}

TEST(RevolvedFoldsTest, InvariantToRigidMotionFarFromTheOrigin) {
  MeshArrays m = Revolved({{0, 8, false},
                           {0, 5.8, false},
                           {0.47, 5.33, true},
                           {0.8, 5.0, false},
                           {5, 5.0, false}});
  const Judged at_origin = Judge(m, 0, 0.8);
  const TriMesh mesh0 = ToTriMesh(m);
  for (auto& p : m.positions) {
    const double x = p[0], z = p[2];
    p = {0.6 * x - 0.8 * z + 1e5, p[1] - 2e5, 0.8 * x + 0.6 * z + 3e5};
  }
  const TriMesh mesh = ToTriMesh(m);
  const MeshMeasures measures = ComputeMeasures(mesh, {}).value();
  EXPECT_EQ(RevolvedFoldEdges(mesh, measures, measures.face_angle, kUpper,
                              at_origin.band),
            at_origin.folds);
}

TEST(RevolvedFoldsTest, InvariantToScale) {
  const MeshArrays m = Revolved({{0, 8, false},
                                 {0, 5.8, false},
                                 {0.47, 5.33, true},
                                 {0.8, 5.0, false},
                                 {5, 5.0, false}});
  const Judged at_one = Judge(m, 0, 0.8);
  ASSERT_FALSE(at_one.folds.empty());
  for (double scale : {1e-3, 1e3}) {
    MeshArrays scaled = m;
    for (auto& p : scaled.positions) {
      for (double& c : p) c *= scale;
    }
    const TriMesh mesh = ToTriMesh(scaled);
    const MeshMeasures measures = ComputeMeasures(mesh, {}).value();
    EXPECT_EQ(RevolvedFoldEdges(mesh, measures, measures.face_angle, kUpper,
                                at_one.band),
              at_one.folds)
        << scale;
  }
}

// flanged_bushing_graded (tests/data/cad_holdout7): the flange's r16 rim
// face is a cylinder 2 tall cut into 20 chord facets 5 wide, rim to rim,
// with two vertices at mid-height by the seam. The 12-degree zig-zag edges
// there are crisp and their bands fit the cylinder exactly, but
// kRevolvedRings rings reach 54 degrees round it (under
// kRevolvedMinSpanDeg): 8 false edges and a net of junctions on the rim.
// Widened (wide_fold_bands), the bands turn far enough: the rim's two
// circles are whole, 8 edges fewer and no junction left on the rim.
TEST(RevolvedFoldsTest, NarrowCylinderBandIsWidened) {
  const auto mesh = ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) +
                                 "/cad_holdout7/flanged_bushing_graded.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  auto detect = [&](bool wide) {
    DetectOptions options;
    options.rules.wide_fold_bands = wide;
    auto result = DetectFeatures(*mesh, options);
    EXPECT_TRUE(result.ok()) << result.status();
    const auto junctions = std::count_if(
        result->corners.begin(), result->corners.end(),
        [](const Corner& c) { return c.kind == CornerKind::kJunction; });
    return std::make_pair(result->edges.size(), junctions);
  };
  const auto narrow = detect(false), wide = detect(true);
  EXPECT_EQ(narrow.first, wide.first + 8);
  EXPECT_GE(narrow.second, wide.second + 8);
}

// Planes meeting at a shallow crease lie on no surface of revolution.
TEST(RevolvedFoldsTest, PlanarCreasesAreNot) {
  for (const MeshArrays& m : {PrismMesh(RegularPolygon(16), 2.0),
                              PrismMesh(RegularPolygon(24), 0.3)}) {
    const TriMesh mesh = ToTriMesh(m);
    const MeshMeasures measures = ComputeMeasures(mesh, {}).value();
    std::vector<int> shallow;
    for (auto e : mesh.edges()) {
      const double a = measures.face_angle[e.idx()];
      if (a >= 8 * kRadPerDeg && a < kUpper) shallow.push_back(e.idx());
    }
    ASSERT_FALSE(shallow.empty());
    EXPECT_TRUE(
        RevolvedFoldEdges(mesh, measures, measures.face_angle, kUpper, shallow)
            .empty());
  }
}

// chamfered_lug_graded (tests/data/cad_holdout7): without the rule its
// chamfered bore's facet folds grow into a net of curves with a junction at
// almost every vertex of the chamfer; with it the bore's two chamfer
// circles are whole and the part has no junction at all.
TEST(RevolvedFoldsTest, ChamferedLugBoreHasNoNet) {
  const auto mesh = ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) +
                                 "/cad_holdout7/chamfered_lug_graded.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  auto junctions = [&](bool rule) {
    DetectOptions options;
    options.rules.revolved_folds = rule;
    const auto result = DetectFeatures(*mesh, options);
    EXPECT_TRUE(result.ok()) << result.status();
    return std::count_if(
        result->corners.begin(), result->corners.end(),
        [](const Corner& c) { return c.kind == CornerKind::kJunction; });
  };
  EXPECT_GT(junctions(false), 50);
  EXPECT_EQ(junctions(true), 0);
}

}  // namespace
}  // namespace ridgeline
