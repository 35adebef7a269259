// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/inscribed_cylinder.h"

#include <cmath>
#include <string>

#include "core/angles.h"
#include "core/detect.h"
#include "core/mesh_file_reader.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr double kUpper = 40 * kRadPerDeg;

struct Judged {
  TriMesh mesh;
  MeshMeasures measures;
  std::vector<int> inscribed;
  int strong = 0;  // Inner edges of face angle >= kUpper.
};

Judged Judge(const MeshArrays& arrays) {
  Judged j;
  j.mesh = ToTriMesh(arrays);
  j.measures = ComputeMeasures(j.mesh, {}).value();
  j.inscribed =
      InscribedCylinderEdges(j.mesh, j.measures, j.measures.face_angle, kUpper)
          .value();
  for (double a : j.measures.face_angle) j.strong += a >= kUpper && a < M_PI;
  return j;
}

// An open tube of radius 0.5 cut like abc_00007974_5's pins: `around`
// vertices a ring, each ring turned by `twist_deg` from the one below, so
// every vertex is on the cylinder but at its own angle and the facets are
// slanted chords whose edges bend 40 degrees and more.
MeshArrays TwistedTube(int around, int rings, double twist_deg,
                       double ring_step) {
  MeshArrays m;
  for (int k = 0; k < rings; ++k) {
    for (int i = 0; i < around; ++i) {
      const double a = 2 * M_PI * i / around + k * twist_deg * kRadPerDeg;
      m.positions.push_back(
          {0.5 * std::cos(a), 0.5 * std::sin(a), k * ring_step});
    }
  }
  auto at = [&](int k, int i) {
    return static_cast<uint32_t>(k * around + (i % around));
  };
  for (int k = 0; k + 1 < rings; ++k) {
    for (int i = 0; i < around; ++i) {
      m.triangles.push_back({at(k, i), at(k, i + 1), at(k + 1, i + 1)});
      m.triangles.push_back({at(k, i), at(k + 1, i + 1), at(k + 1, i)});
    }
  }
  return m;
}

TEST(InscribedCylinderTest, IrregularThinCylinderFacetEdgesAreInscribed) {
  const Judged j = Judge(TwistedTube(5, 8, 37, 0.6));
  ASSERT_GT(j.strong, 10);
  // Every strong inner edge away from the tube's open ends.
  int inner_strong = 0;
  for (auto e : j.mesh.edges()) {
    const double z0 = j.mesh.point(e.v0())[2], z1 = j.mesh.point(e.v1())[2];
    const bool inner = std::min(z0, z1) > 0.7 && std::max(z0, z1) < 3.5;
    inner_strong += inner && j.measures.face_angle[e.idx()] >= kUpper;
  }
  ASSERT_GT(inner_strong, 10);
  EXPECT_GE(static_cast<int>(j.inscribed.size()), inner_strong);
}

TEST(InscribedCylinderTest, InvariantToRigidMotionFarFromTheOrigin) {
  MeshArrays tube = TwistedTube(5, 8, 37, 0.6);
  const Judged at_origin = Judge(tube);
  for (auto& p : tube.positions) {
    const double x = p[0], y = p[1];
    p = {0.6 * x - 0.8 * p[2] + 1e5, y - 2e5, 0.8 * x + 0.6 * p[2] + 3e5};
  }
  EXPECT_EQ(Judge(tube).inscribed, at_origin.inscribed);
}

// A prism's lines (a hexagonal bar, a box) give three positions round an
// edge, its line and the next two: the smooth-turning run rules judge them
// (edge_contrast.h), and this rule leaves them alone, as it leaves every
// rim where a cap faces along the axis.
TEST(InscribedCylinderTest, PrismsBoxesAndRimsAreNot) {
  for (const MeshArrays& m :
       {PrismMesh(RegularPolygon(6), 2.0), PrismMesh(RegularPolygon(8), 0.3),
        CubeMesh(1), CubeMesh(3), ConeMesh(5, 1.0)}) {
    const Judged j = Judge(m);
    EXPECT_GT(j.strong, 0);
    EXPECT_TRUE(j.inscribed.empty());
  }
}

// The points put on a cylinder are the vertices of the faces at the ends
// of the inscribed edges, what each fit saw, and nothing else.
TEST(InscribedCylinderTest, PointsAreThoseTheFitsSaw) {
  const Judged j = Judge(TwistedTube(5, 8, 37, 0.6));
  ASSERT_FALSE(j.inscribed.empty());
  std::vector<uint8_t> seen(j.mesh.n_vertices(), 0);
  for (int e : j.inscribed) {
    const auto h = j.mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    for (auto v : {j.mesh.from_vertex_handle(h), j.mesh.to_vertex_handle(h)}) {
      for (auto f : j.mesh.vf_range(v)) {
        for (auto w : j.mesh.fv_range(f)) seen[w.idx()] = 1;
      }
    }
  }
  EXPECT_EQ(InscribedCylinderPoints(j.mesh, j.inscribed), seen);
  EXPECT_TRUE(InscribedCylinderPoints(j.mesh, {}).empty());
}

// abc_00007974_5's two pins (radius 0.5 round y = 5.6, z = -11.15) end in
// rims of four points, turning 90 degrees at each: one circle each in the
// CAD model. Their chords are inscribed, so with cylinder_rims no rim
// vertex is a turn; without it all 16 are.
TEST(InscribedCylinderTest, PinRimsAreNoTurns) {
  const auto mesh = ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) +
                                 "/abc_00007974_5.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  auto turns_on_pins = [&](bool rule) {
    DetectOptions options;
    options.rules.cylinder_rims = rule;
    const auto result = DetectFeatures(*mesh, options);
    EXPECT_TRUE(result.ok()) << result.status();
    int turns = 0;
    for (const Corner& c : result->corners) {
      const auto& p = mesh->positions[c.vertex];
      turns += c.kind == CornerKind::kTurn && std::abs(p[1] - 5.6) < 0.51 &&
               std::abs(p[2] + 11.15) < 0.51;
    }
    return turns;
  };
  EXPECT_EQ(turns_on_pins(true), 0);
  EXPECT_EQ(turns_on_pins(false), 16);
}

TEST(InscribedCylinderTest, StopsWhenAsked) {
  const Judged j = Judge(CubeMesh(2));
  StopToken stop;
  stop.RequestStop();
  EXPECT_EQ(InscribedCylinderEdges(j.mesh, j.measures, j.measures.face_angle,
                                   kUpper, &stop)
                .status()
                .code(),
            absl::StatusCode::kCancelled);
}

}  // namespace
}  // namespace ridgeline
