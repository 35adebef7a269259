// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/vertex_strength.h"

#include <cmath>

#include "core/angles.h"
#include "core/measures.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kDefect{80 * kRadPerDeg, 20 * kRadPerDeg, 3};
const UrlThresholds kEdgeAngle{80 * kRadPerDeg, 15 * kRadPerDeg, 2};

TEST(AngleDefectStrengthTest, CubeCornersAreStrongFaceVerticesAreNot) {
  const TriMesh mesh = ToTriMesh(CubeMesh(2));
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  AngleDefectStrength strength(mesh, m->angle_defect, kDefect);
  int strong = 0;
  for (auto v : mesh.vertices()) strong += strength.IsStrong(v.idx());
  EXPECT_EQ(strong, 8);
}

TEST(AngleDefectStrengthTest, RelativeRuleNeedsRTimesEveryNeighbour) {
  const TriMesh mesh =
      ToTriMesh(HeightFieldMesh([](double, double) { return 0.0; }, 4));
  const int centre = 2 * 5 + 2;
  std::vector<double> defect(mesh.n_vertices(), 5 * kRadPerDeg);
  defect[centre] = 25 * kRadPerDeg;  // >= theta_l and >= 3 * 5.
  AngleDefectStrength strong(mesh, defect, kDefect);
  EXPECT_TRUE(strong.IsStrong(centre));
  EXPECT_FALSE(strong.IsStrong(0));

  defect[centre + 1] = -10 * kRadPerDeg;  // |d| of a neighbour: 25 < 3 * 10.
  AngleDefectStrength weak(mesh, defect, kDefect);
  EXPECT_FALSE(weak.IsStrong(centre));

  defect[centre] =
      -85 * kRadPerDeg;  // Above theta_u: strong whatever the ring.
  AngleDefectStrength upper(mesh, defect, kDefect);
  EXPECT_TRUE(upper.IsStrong(centre));
}

TEST(ChainEdgeAnglesTest, OpenEndsArePiClosedChainsWrap) {
  const TriMesh mesh = ToTriMesh(DiskMesh(4));  // Rim 1..4 is a square.
  const std::vector<double> closed = ChainEdgeAngles(mesh, {1, 2, 3, 4}, true);
  for (double a : closed) EXPECT_NEAR(a, M_PI / 2, 1e-12);
  const std::vector<double> open = ChainEdgeAngles(mesh, {1, 0, 3}, false);
  EXPECT_EQ(open.front(), M_PI);
  EXPECT_EQ(open.back(), M_PI);
  EXPECT_NEAR(open[1], 0, 1e-12);  // 1 -> centre -> 3 is straight.
}

TEST(IsStrongInCurveTest, UpperOrRelativeToNeighbours) {
  const std::vector<double> a = {
      M_PI, 0.05, 0.1, 0.5, 0.1, 0.05, 90 * kRadPerDeg, 0.3, M_PI};
  EXPECT_FALSE(IsStrongInCurve(a, 1, false, kEdgeAngle));  // Below theta_l.
  // 0.5 >= 2 x each of the two positions either side.
  EXPECT_TRUE(IsStrongInCurve(a, 3, false, kEdgeAngle));
  EXPECT_TRUE(IsStrongInCurve(a, 6, false, kEdgeAngle));   // >= theta_u.
  EXPECT_FALSE(IsStrongInCurve(a, 7, false, kEdgeAngle));  // Next to an end.
  EXPECT_TRUE(IsStrongInCurve(a, 0, false, kEdgeAngle));   // An end.
  // A noisy smooth curve: 0.3 beats its nearest neighbours by 2x, but not
  // the ones two away.
  const std::vector<double> noisy = {0.26, 0.1, 0.3, 0.12, 0.28};
  EXPECT_FALSE(IsStrongInCurve(noisy, 2, false, kEdgeAngle));
  // Closed: position 0 has neighbours 0.3 and 0.1 (wrapped), and 0.1.
  const std::vector<double> c = {0.7, 0.1, 0.1, 0.3};
  EXPECT_TRUE(IsStrongInCurve(c, 0, true, kEdgeAngle));
  EXPECT_FALSE(IsStrongInCurve(c, 3, true, kEdgeAngle));
}

}  // namespace
}  // namespace ridgeline
