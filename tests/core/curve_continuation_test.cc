// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/curve_continuation.h"

#include <cmath>
#include <set>
#include <vector>

#include "core/angles.h"
#include "core/curve_growing.h"
#include "core/detect.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

using Point = TriMesh::Point;

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

// A round post (radius 10.5, height 3) whose top edge is chamfered 0.5 x
// 0.5 as CAD meshers cut it: the chamfer's two circles of k vertices are
// offset by half a step, so the strip between them is cut by diagonals
// that bend and run nearly along the circles. Vertices: 0 the top
// centre, 1..k the top circle (radius 10), k+1..2k the chamfer's lower
// circle, 2k+1..3k the bottom circle, 3k+1 the bottom centre.
MeshArrays ChamferedPostMesh(int k) {
  MeshArrays m;
  const double r = 10, c = 0.5, h = 3;
  m.positions.push_back({0, 0, h});
  auto ring = [&](double radius, double z, double offset) {
    for (int i = 0; i < k; ++i) {
      const double t = 2 * M_PI * (i + offset) / k;
      m.positions.push_back({radius * std::cos(t), radius * std::sin(t), z});
    }
  };
  ring(r, h, 0);
  ring(r + c, h - c, 0.5);
  ring(r + c, 0, 0.5);
  m.positions.push_back({0, 0, 0});
  const uint32_t top = 0, bottom = 3 * k + 1;
  auto a = [&](int i) { return static_cast<uint32_t>(1 + (i + k) % k); };
  auto b = [&](int i) { return static_cast<uint32_t>(1 + k + (i + k) % k); };
  auto d = [&](int i) {
    return static_cast<uint32_t>(1 + 2 * k + (i + k) % k);
  };
  for (int i = 0; i < k; ++i) {
    m.triangles.push_back({top, a(i), a(i + 1)});
    m.triangles.push_back({a(i), b(i - 1), b(i)});
    m.triangles.push_back({a(i), b(i), a(i + 1)});
    m.triangles.push_back({b(i), d(i), d(i + 1)});
    m.triangles.push_back({b(i), d(i + 1), b(i + 1)});
    m.triangles.push_back({bottom, d(i + 1), d(i)});
  }
  return m;
}

// Grows the post's lower chamfer circle from its first edge.
GrownCurve GrowLowerCircle(const TriMesh& mesh, const std::vector<double>& a,
                           int k, const CurveContinuation* continuation) {
  std::vector<uint8_t> visited(mesh.n_edges(), 0);
  const int seed = EdgeBetween(mesh, 1 + k, 2 + k);
  return GrowCurve(
      mesh, a, [&](int) { return kFace; }, seed, visited,
      [](int) { return false; }, nullptr, continuation);
}

TEST(TurnsSteadilyTest, ARegularPolygonAndAStraightLine) {
  std::vector<Point> p;
  for (int i = 0; i < 4; ++i) {
    const double t = 2 * M_PI * i / 24;
    p.emplace_back(std::cos(t), std::sin(t), 0);
  }
  EXPECT_TRUE(TurnsSteadily(p[0], p[1], p[2], p[3]));
  EXPECT_TRUE(TurnsSteadily(p[3], p[2], p[1], p[0]));
  EXPECT_TRUE(TurnsSteadily(Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0),
                            Point(3, 0.01, 0)));
}

TEST(TurnsSteadilyTest, NotAZigZagAnotherTurnOrAnotherPlane) {
  // Turning back the other way at c (a strip's diagonals).
  EXPECT_FALSE(TurnsSteadily(Point(0, 0, 0), Point(1, 0, 0), Point(2, 0.3, 0),
                             Point(3, 0.3, 0)));
  // 15 degrees at b, 40 at c.
  const double t1 = 15 * kRadPerDeg, t2 = 55 * kRadPerDeg;
  const Point c(1 + std::cos(t1), std::sin(t1), 0);
  EXPECT_FALSE(TurnsSteadily(Point(0, 0, 0), Point(1, 0, 0), c,
                             c + Point(std::cos(t2), std::sin(t2), 0)));
  // The same turn, but out of the plane the curve turned in.
  EXPECT_FALSE(TurnsSteadily(Point(0, 0, 0), Point(1, 0, 0), c,
                             c + Point(std::cos(2 * t1), 0, std::sin(2 * t1))));
}

TEST(CurveContinuationTest, ClosesAChamferCircleTheRatioTestStops) {
  const int k = 24;
  const TriMesh mesh = ToTriMesh(ChamferedPostMesh(k));
  ASSERT_GT(SignedVolume(mesh), 0);
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  // The premise: the lower circle reads under theta_u, its diagonals more
  // than a quarter of it.
  const int circle = EdgeBetween(mesh, 1 + k, 2 + k);
  const int diagonal = EdgeBetween(mesh, 2, 1 + k);
  ASSERT_LT(m->face_angle[circle], kFace.upper_rad);
  ASSERT_GT(4 * m->face_angle[diagonal], m->face_angle[circle]);

  const GrownCurve paper = GrowLowerCircle(mesh, m->face_angle, k, nullptr);
  EXPECT_FALSE(paper.closed);
  EXPECT_LT(paper.edges.size(), 3u);

  const GrowingThresholds growing(mesh, m->face_angle, kFace, nullptr);
  const CurveContinuation continuation(mesh, m->face_angle, growing, nullptr);
  const GrownCurve c = GrowLowerCircle(mesh, m->face_angle, k, &continuation);
  EXPECT_TRUE(c.closed);
  ASSERT_EQ(c.edges.size(), static_cast<size_t>(k));
  EXPECT_EQ(c.continued_steps, k - 1);
  for (int v : c.vertices) {
    EXPECT_GT(v, k);
    EXPECT_LE(v, 2 * k);
  }
}

TEST(CurveContinuationTest, NotOnNoisyGround) {
  const int k = 24;
  const TriMesh mesh = ToTriMesh(ChamferedPostMesh(k));
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  const GrowingThresholds growing(mesh, m->face_angle, kFace, nullptr);
  const std::vector<uint8_t> noisy(mesh.n_vertices(), 1);
  const CurveContinuation continuation(mesh, m->face_angle, growing, &noisy);
  const GrownCurve c = GrowLowerCircle(mesh, m->face_angle, k, &continuation);
  EXPECT_FALSE(c.closed);
  EXPECT_EQ(c.continued_steps, 0);
}

TEST(CurveContinuationTest, NotIntoAnEdgeOfAnotherAngle) {
  // The same circle, its next edges flattened to a third of its angle: the
  // shape goes on, the crease does not.
  const int k = 24;
  const TriMesh mesh = ToTriMesh(ChamferedPostMesh(k));
  const auto m = ComputeMeasures(mesh, {});
  ASSERT_TRUE(m.ok());
  std::vector<double> a = m->face_angle;
  for (int i = 2; i < k; ++i) {
    a[EdgeBetween(mesh, 1 + k + i, 1 + k + (i + 1) % k)] /= 3;
  }
  const GrowingThresholds growing(mesh, a, kFace, nullptr);
  const CurveContinuation continuation(mesh, a, growing, nullptr);
  const GrownCurve c = GrowLowerCircle(mesh, a, k, &continuation);
  EXPECT_FALSE(c.closed);
  EXPECT_LE(c.edges.size(), 3u);
}

TEST(CurveContinuationTest, DetectsTheWholeCircleSplitOrNot) {
  const MeshArrays post = ChamferedPostMesh(24);
  const SubdividedMesh split = MidpointSubdivide(post);
  for (const MeshArrays* mesh : {&post, &split.mesh}) {
    int circle_edges[2] = {0, 0};  // Rule off, on.
    for (int on = 0; on < 2; ++on) {
      DetectOptions options;
      options.rules.curve_continuation = on != 0;
      const auto r = DetectFeatures(*mesh, options);
      ASSERT_TRUE(r.ok()) << r.status();
      for (const auto& e : r->edges) {
        const auto& p = mesh->positions[e.v0];
        const auto& q = mesh->positions[e.v1];
        circle_edges[on] +=
            std::fabs(p[2] - 2.5) < 1e-9 && std::fabs(q[2] - 2.5) < 1e-9;
      }
    }
    const int whole = mesh == &post ? 24 : 48;
    EXPECT_LT(circle_edges[0], whole);
    EXPECT_EQ(circle_edges[1], whole);
  }
}

}  // namespace
}  // namespace ridgeline
