// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/measures.h"

#include <cmath>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr double kEps = 1e-12;

TEST(MeasuresTest, CubeFaceAnglesAreRightOnRidgesAndZeroElsewhere) {
  for (int n : {1, 3}) {
    const TriMesh mesh = ToTriMesh(CubeMesh(n));
    const auto m = ComputeMeasures(mesh, {});
    ASSERT_TRUE(m.ok()) << m.status();
    int ridge = 0;
    for (auto e : mesh.edges()) {
      const double a = m->face_angle[e.idx()];
      // On a ridge both ends have two coordinates in {0, 1}.
      const auto p = mesh.point(e.v0()), q = mesh.point(e.v1());
      int shared_extreme = 0;
      for (int k = 0; k < 3; ++k) {
        const bool pe = p[k] == 0 || p[k] == 1, qe = q[k] == 0 || q[k] == 1;
        if (pe && qe && p[k] == q[k]) ++shared_extreme;
      }
      if (shared_extreme == 2) {
        ++ridge;
        EXPECT_NEAR(a, M_PI / 2, kEps);
      } else {
        EXPECT_NEAR(a, 0, 1e-7);
      }
    }
    EXPECT_EQ(ridge, 12 * n);
  }
}

TEST(MeasuresTest, CubeDefectsArePiOverTwoAtCornersOnly) {
  const TriMesh mesh = ToTriMesh(CubeMesh(2));
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  int corners = 0;
  double total = 0;
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    const bool corner = (p[0] == 0 || p[0] == 1) && (p[1] == 0 || p[1] == 1) &&
                        (p[2] == 0 || p[2] == 1);
    const double d = m->angle_defect[v.idx()];
    total += d;
    if (corner) {
      ++corners;
      EXPECT_NEAR(d, M_PI / 2, kEps);
    } else {
      EXPECT_NEAR(d, 0, kEps);
    }
  }
  EXPECT_EQ(corners, 8);
  EXPECT_NEAR(total, 4 * M_PI, 1e-10);  // Gauss-Bonnet, genus 0.
}

TEST(MeasuresTest, BoundaryEdgesArePiAndBoundaryDefectUsesOnePi) {
  const TriMesh mesh = ToTriMesh(DiskMesh(8));
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  for (auto e : mesh.edges()) {
    EXPECT_NEAR(m->face_angle[e.idx()], e.is_boundary() ? M_PI : 0, kEps);
  }
  // Rim vertex of a regular octagon: pi minus the interior angle 3 pi / 4.
  EXPECT_NEAR(m->angle_defect[1], M_PI / 4, kEps);
  EXPECT_NEAR(m->angle_defect[0], 0, kEps);
}

TEST(MeasuresTest, NonManifoldFlagForcesPi) {
  const TriMesh mesh = ToTriMesh(CubeMesh(1));
  std::vector<bool> flag(mesh.n_edges(), false);
  int flat = -1;
  const auto m0 = ComputeMeasures(mesh, {});
  for (auto e : mesh.edges()) {
    if (m0->face_angle[e.idx()] < 1e-9) flat = e.idx();
  }
  ASSERT_GE(flat, 0);
  flag[flat] = true;
  const auto m = ComputeMeasures(mesh, flag);
  EXPECT_EQ(m->face_angle[flat], M_PI);
}

TEST(MeasuresTest, ZeroAreaFaceBorrowsANormalAndNothingIsNaN) {
  // A unit square split at the midpoint of its bottom edge, with a sliver
  // (0,0)-(0.5,0)-(1,0) below it: collinear corners, zero area.
  MeshArrays a;
  a.positions = {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0},
                 {1, 1, 0}, {0, 1, 0},   {0.5, -1, 0.5}};
  a.triangles = {{0, 1, 4},
                 {1, 3, 4},
                 {1, 2, 3},
                 // The sliver, glued to edges 0-1 and 1-2 from below via 5.
                 {0, 5, 2},
                 {0, 2, 1}};
  const TriMesh mesh = ToTriMesh(a);
  ASSERT_EQ(mesh.n_faces(), 5u);
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->zero_area_faces, 1);
  EXPECT_EQ(m->borrowed_normals, 1);
  for (double x : m->face_angle) EXPECT_FALSE(std::isnan(x));
  for (double x : m->angle_defect) EXPECT_FALSE(std::isnan(x));
  for (const auto& n : m->face_normal) EXPECT_NEAR(n.norm(), 1.0, 1e-12);
}

TEST(MeasuresTest, LargeMeshUsesTwoThreadsWithTheSameResult) {
  // Big enough for the parallel split; compare against the serial answer
  // computed face by face with OpenMesh's own formulas.
  const TriMesh mesh = ToTriMesh(CubeMesh(80));
  ASSERT_GT(mesh.n_faces(), 1u << 15);
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  for (auto e : mesh.edges()) {
    if (e.is_boundary()) continue;
    const double expected = std::fabs(mesh.calc_dihedral_angle(e));
    ASSERT_NEAR(m->face_angle[e.idx()], expected, 1e-7);
  }
  const auto again = ComputeMeasures(mesh, {});
  EXPECT_EQ(m->face_angle, again->face_angle);
  EXPECT_EQ(m->angle_defect, again->angle_defect);
}

TEST(MeasuresTest, StopsWhenAsked) {
  const TriMesh mesh = ToTriMesh(CubeMesh(4));
  StopToken stop;
  stop.RequestStop();
  EXPECT_EQ(ComputeMeasures(mesh, {}, {}, &stop).status().code(),
            absl::StatusCode::kCancelled);
}

TEST(MeasuresTest, TurningAngle) {
  using V = OpenMesh::Vec3d;
  EXPECT_NEAR(TurningAngle(V(0, 0, 0), V(1, 0, 0), V(2, 0, 0)), 0, kEps);
  EXPECT_NEAR(TurningAngle(V(0, 0, 0), V(1, 0, 0), V(1, 1, 0)), M_PI / 2, kEps);
  EXPECT_NEAR(TurningAngle(V(0, 0, 0), V(1, 0, 0), V(0, 0, 0)), M_PI, kEps);
  EXPECT_EQ(TurningAngle(V(1, 0, 0), V(1, 0, 0), V(2, 0, 0)), 0);
}

// A tilted plane 1e5 from the origin: its edges bend by float noise
// (1e-11 either way), which is no convexity (core/bend_sign.h); a crease's
// sign is kept.
TEST(MeasuresTest, EdgeConvexityIgnoresFloatNoise) {
  for (double fold : {0.0, 0.5}) {
    MeshArrays arrays = HeightFieldMesh(
        [&](double x, double y) {
          return 0.37 * x + 0.21 * y + fold * std::fabs(x);
        },
        8);
    for (auto& p : arrays.positions) {
      p = {p[0] + 1e5, p[1] - 2e5, p[2] + 3e5};
    }
    const TriMesh mesh = ToTriMesh(arrays);
    const auto m = ComputeMeasures(mesh, {});
    ASSERT_TRUE(m.ok()) << m.status();
    int valley = 0, signed_flat = 0;
    for (auto e : mesh.edges()) {
      if (e.is_boundary()) continue;
      const int c = EdgeConvexity(mesh, *m, e.idx());
      const bool on_fold = fold > 0 && mesh.point(e.v0())[0] == 1e5 &&
                           mesh.point(e.v1())[0] == 1e5;
      if (on_fold) {
        valley += c == -1;
      } else {
        signed_flat += c != 0;
      }
    }
    EXPECT_EQ(valley, fold > 0 ? 8 : 0);
    EXPECT_EQ(signed_flat, 0);
  }
}

}  // namespace
}  // namespace ridgeline
