// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/crease_gaps.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/measures.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

const UrlThresholds kDefect{80 * kRadPerDeg, 20 * kRadPerDeg, 3};

// The vertex of `mesh` at (x, y, z).
int VertexAt(const TriMesh& mesh, double x, double y, double z) {
  for (auto v : mesh.vertices()) {
    if ((mesh.point(v) - TriMesh::Point(x, y, z)).norm() < 1e-9) {
      return v.idx();
    }
  }
  return -1;
}

// Every edge of face angle >= 40 deg but `removed`, then the gaps found.
std::vector<int> GapsWithout(const TriMesh& mesh,
                             const std::vector<int>& removed) {
  const auto m = ComputeMeasures(mesh, {});
  std::vector<int> edges;
  for (size_t e = 0; e < mesh.n_edges(); ++e) {
    if (m->face_angle[e] >= 40 * kRadPerDeg &&
        std::find(removed.begin(), removed.end(), e) == removed.end()) {
      edges.push_back(static_cast<int>(e));
    }
  }
  AngleDefectStrength strength(mesh, m->angle_defect, kDefect);
  return CreaseGapEdges(mesh, m->face_normal, edges, strength);
}

// CubeMesh(n)'s ridge along x at y = z = 0, as its n edges from x = 0.
std::vector<int> BottomFrontRidge(const TriMesh& mesh, int n) {
  std::vector<int> out;
  for (int i = 0; i < n; ++i) {
    out.push_back(EdgeBetween(mesh, VertexAt(mesh, double(i) / n, 0, 0),
                              VertexAt(mesh, double(i + 1) / n, 0, 0)));
  }
  return out;
}

TEST(CreaseGapsTest, MissingEdgeInTheMiddleOfARidgeIsFound) {
  const TriMesh mesh = ToTriMesh(CubeMesh(3));
  const int middle = BottomFrontRidge(mesh, 3)[1];
  ASSERT_GE(middle, 0);
  EXPECT_THAT(GapsWithout(mesh, {middle}), ElementsAre(middle));
}

TEST(CreaseGapsTest, GapsUpToTheLimitAreFoundLongerOnesAreNot) {
  const TriMesh mesh = ToTriMesh(CubeMesh(kMaxGapEdges + 3));
  std::vector<int> ridge = BottomFrontRidge(mesh, kMaxGapEdges + 3);
  std::vector<int> gap(ridge.begin() + 1, ridge.begin() + 1 + kMaxGapEdges);
  std::vector<int> found = GapsWithout(mesh, gap);
  std::sort(gap.begin(), gap.end());
  EXPECT_EQ(found, gap);
  gap = std::vector<int>(ridge.begin() + 1, ridge.begin() + 2 + kMaxGapEdges);
  EXPECT_THAT(GapsWithout(mesh, gap), IsEmpty());
}

TEST(CreaseGapsTest, ARimLoopMissingAnEdgeIsClosed) {
  const TriMesh mesh = ToTriMesh(ConeMesh(32, std::sqrt(3.0)));
  // The rim: the edges between two rim vertices (1..32; 0 is the apex).
  const int rim_edge = EdgeBetween(mesh, 5, 6);
  ASSERT_GE(rim_edge, 0);
  EXPECT_THAT(GapsWithout(mesh, {rim_edge}), ElementsAre(rim_edge));
}

TEST(CreaseGapsTest, NoGapIsBridgedRoundACorner) {
  // The ridge along x loses its last edge and the ridge along y at x = 1
  // its first: both stop one edge short of their common corner. Joining
  // them would turn by 90 degrees there; that corner is the third ridge's.
  const TriMesh mesh = ToTriMesh(CubeMesh(3));
  const int corner = VertexAt(mesh, 1, 0, 0);
  const int last_x = EdgeBetween(mesh, VertexAt(mesh, 2.0 / 3, 0, 0), corner);
  const int first_z = EdgeBetween(mesh, corner, VertexAt(mesh, 1, 0, 1.0 / 3));
  ASSERT_GE(last_x, 0);
  ASSERT_GE(first_z, 0);
  EXPECT_THAT(GapsWithout(mesh, {last_x, first_z}), IsEmpty());
}

TEST(CreaseGapsTest, FlatEdgesNeverBridge) {
  // Two pieces of a path on a plane, one flat edge apart, in line: the
  // ends face each other, but nothing sharp joins them.
  const TriMesh mesh =
      ToTriMesh(HeightFieldMesh([](double, double) { return 0.0; }, 6));
  const auto m = ComputeMeasures(mesh, {});
  auto id = [](int i, int j) { return j * 7 + i; };
  const std::vector<int> pieces = {EdgeBetween(mesh, id(1, 3), id(2, 3)),
                                   EdgeBetween(mesh, id(3, 3), id(4, 3))};
  AngleDefectStrength strength(mesh, m->angle_defect, kDefect);
  EXPECT_THAT(CreaseGapEdges(mesh, m->face_normal, pieces, strength),
              IsEmpty());
}

}  // namespace
}  // namespace ridgeline
