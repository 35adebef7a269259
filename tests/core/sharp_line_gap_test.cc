// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/sharp_line_gap.h"

#include <cmath>
#include <vector>

#include "core/angles.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr double kUpper = 40 * kRadPerDeg;

// A crease q - p0 - p1 - p2 - p3 - r in the plane z = 0, turning by
// `turn1_deg` at p1 and `turn2_deg` at p2 (the same way), straight on at p0
// and p3, fanned from a centre c beside it. The angles are set by hand below:
// IsSharpLineGap reads the crease's geometry only for its turns.
struct Crease {
  TriMesh mesh;
  int q0 = -1, e01 = -1, e12 = -1, e23 = -1, e3r = -1, c1 = -1, c2 = -1;
};
Crease MakeCrease(double turn1_deg, double turn2_deg) {
  MeshArrays a;
  const double h1 = turn1_deg * kRadPerDeg;
  const double h2 = h1 + turn2_deg * kRadPerDeg;
  const std::array<double, 3> p1{1, 0, 0};
  const std::array<double, 3> p2{p1[0] + std::cos(h1), std::sin(h1), 0};
  const std::array<double, 3> p3{p2[0] + std::cos(h2), p2[1] + std::sin(h2), 0};
  a.positions = {{0, 0, 0},
                 p1,
                 p2,
                 p3,
                 {1.5, 3, 0},
                 {-1, 0, 0},
                 {p3[0] + std::cos(h2), p3[1] + std::sin(h2), 0}};
  a.triangles = {{4, 0, 5}, {4, 1, 0}, {4, 2, 1}, {4, 3, 2}, {4, 6, 3}};
  Crease c;
  c.mesh = ToTriMesh(a);
  c.q0 = EdgeBetween(c.mesh, 5, 0);
  c.e01 = EdgeBetween(c.mesh, 0, 1);
  c.e12 = EdgeBetween(c.mesh, 1, 2);
  c.e23 = EdgeBetween(c.mesh, 2, 3);
  c.e3r = EdgeBetween(c.mesh, 3, 6);
  c.c1 = EdgeBetween(c.mesh, 4, 1);
  c.c2 = EdgeBetween(c.mesh, 4, 2);
  return c;
}

struct Angles {
  std::vector<double> face, signed_angle;
  explicit Angles(const TriMesh& mesh)
      : face(mesh.n_edges(), 0), signed_angle(face) {}
  void Set(int e, double deg, int sign = 1) {
    face[e] = deg * kRadPerDeg;
    signed_angle[e] = sign * face[e];
  }
};

bool Gap(const Crease& c, const Angles& a) {
  return IsSharpLineGap(c.mesh, a.face, a.signed_angle, kUpper, c.e12);
}

// The sprocket's chain chamfer round a tooth-tip round: 45-degree edges
// either side of a 36-degree chord, the crease turning 20 degrees at each
// end of it.
TEST(SharpLineGapTest, AChordBetweenTwoSharpEdgesOfItsCreaseIsAGap) {
  const Crease c = MakeCrease(20, 20);
  Angles a(c.mesh);
  a.Set(c.q0, 45);
  a.Set(c.e3r, 45);
  a.Set(c.e01, 45);
  a.Set(c.e12, 36);
  a.Set(c.e23, 45);
  EXPECT_TRUE(Gap(c, a));
  // Turning by up to kGapMaxTurnDeg at an end, not more.
  EXPECT_TRUE(Gap(MakeCrease(20, kGapMaxTurnDeg - 1), a));
  EXPECT_FALSE(Gap(MakeCrease(20, kGapMaxTurnDeg + 1), a));
  // A crease sharp for one edge only beyond an end is no sharp line.
  a.Set(c.e3r, 30);
  EXPECT_FALSE(Gap(c, a));
}

TEST(SharpLineGapTest, NotWhenAnEndIsNoCreaseOfItsBendGoingOn) {
  const Crease c = MakeCrease(20, 20);
  Angles a(c.mesh);
  a.Set(c.q0, 45);
  a.Set(c.e3r, 45);
  a.Set(c.e01, 45);
  a.Set(c.e12, 36);
  a.Set(c.e23, 30);  // Below theta_u: no sharp edge at that end.
  EXPECT_FALSE(Gap(c, a));
  a.Set(c.e23, 45, -1);  // Sharp, but bending the other way.
  EXPECT_FALSE(Gap(c, a));
  a.Set(c.e23, 45);
  a.Set(c.c2, 45);  // Two sharp edges at p2: the crease goes on elsewhere.
  EXPECT_FALSE(Gap(c, a));
}

TEST(SharpLineGapTest, NotForAShallowEdgeNorASharpOne) {
  const Crease c = MakeCrease(20, 20);
  Angles a(c.mesh);
  a.Set(c.q0, 45);
  a.Set(c.e3r, 45);
  a.Set(c.e01, 45);
  a.Set(c.e23, 45);
  a.Set(c.e12, kGapMinDeg - 1);  // Noise's size: averaged, as before.
  EXPECT_FALSE(Gap(c, a));
  a.Set(c.e12, 45);  // Sharp on its own: line averaging leaves it anyway.
  EXPECT_FALSE(Gap(c, a));
  a.Set(c.e12, 36, -1);  // Against its crease's bend.
  EXPECT_FALSE(Gap(c, a));
}

}  // namespace
}  // namespace ridgeline
