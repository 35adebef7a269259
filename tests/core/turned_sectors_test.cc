// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/turned_sectors.h"

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/angles.h"
#include "core/detect.h"
#include "core/measures.h"
#include "core/mesh_file_reader.h"
#include "core/sector_corners.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const double kFloor = 8 * kRadPerDeg;   // The defect floor the curves pass.
const double kUpper = 40 * kRadPerDeg;  // theta_u of the face angles.

// The star of a louvre wall's foot (vertex 0): the sheet's underside z = 0
// round three quarters of it (three triangles, two flat edges between
// them), the end wall x = 0 from the foot line (+y, vertex 2) up the hood's
// edge (vertex 3, rising at `hood_deg`), and the hood's underside from there
// back to the bend line (-x, vertex 4). Creases: the foot line and the hood's
// edge fold 90 degrees, the bend line `hood_deg`; the defect is -hood_deg,
// the spherical excess of the three.
MeshArrays LouvreFoot(double hood_deg) {
  const double c = std::cos(hood_deg * kRadPerDeg);
  const double s = std::sin(hood_deg * kRadPerDeg);
  MeshArrays m;
  m.positions = {{0, 0, 0},         {0, -5, 0}, {0, 5, 0},
                 {0, 5 * c, 5 * s}, {-5, 0, 0}, {5, 0, 0}};
  m.triangles = {{0, 4, 1}, {0, 1, 5}, {0, 5, 2}, {0, 2, 3}, {0, 3, 4}};
  return m;
}

MeshMeasures Measures(const TriMesh& mesh) {
  auto m = ComputeMeasures(mesh, std::vector<bool>(mesh.n_edges(), false));
  EXPECT_TRUE(m.ok());
  return *m;
}

int EdgeOf(const TriMesh& mesh, int a, int b) {
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(a))) {
    if (mesh.to_vertex_handle(h).idx() == b) return mesh.edge_handle(h).idx();
  }
  return -1;
}

// The one-edge piece of the wall's foot, from vertex 0 to vertex 2.
Subcurve FootPiece(const TriMesh& mesh) {
  Subcurve s;
  s.vertices = {0, 2};
  s.edges = {EdgeOf(mesh, 0, 2)};
  return s;
}

TEST(TurnedSectorsTest, TheLouvreFootIsASectorCornerOnlyWithTheLowFloor) {
  const TriMesh mesh = ToTriMesh(LouvreFoot(25));
  const MeshMeasures m = Measures(mesh);
  ASSERT_NEAR(std::fabs(m.angle_defect[0]), 25 * kRadPerDeg, 1e-9);
  ASSERT_NEAR(m.face_angle[EdgeOf(mesh, 0, 4)], 25 * kRadPerDeg, 1e-9);
  ASSERT_NEAR(m.face_angle[EdgeOf(mesh, 0, 2)], M_PI / 2, 1e-9);
  ASSERT_NEAR(m.face_angle[EdgeOf(mesh, 0, 3)], M_PI / 2, 1e-9);
  // Two creases of 30 degrees or more: no sector corner by the default.
  EXPECT_FALSE(IsSectorCorner(mesh, m.face_angle, m.face_angle, m.face_normal,
                              m.angle_defect, kFloor, 0));
  EXPECT_TRUE(IsSectorCorner(mesh, m.face_angle, m.face_angle, m.face_normal,
                             m.angle_defect, kFloor, 0, kFloor));
}

TEST(TurnedSectorsTest, MarksOnlyATurnedEndOfAStrongPiece) {
  const TriMesh mesh = ToTriMesh(LouvreFoot(25));
  const MeshMeasures m = Measures(mesh);
  std::vector<Subcurve> pieces = {FootPiece(mesh), FootPiece(mesh)};
  // The first piece's curve turned at vertex 0, the second's did not.
  const std::vector<std::array<bool, 2>> turned = {{true, false},
                                                   {false, false}};
  MarkTurnedSectorCorners(mesh, m.face_angle, m.face_angle, m.face_normal,
                          kUpper, m.angle_defect, kFloor, turned, pieces);
  EXPECT_TRUE(pieces[0].corner_front);
  EXPECT_FALSE(pieces[0].corner_back);
  EXPECT_FALSE(pieces[1].corner_front);
  // A piece with an edge under theta_u is left to the edge count.
  std::vector<Subcurve> shallow = {FootPiece(mesh)};
  MarkTurnedSectorCorners(mesh, m.face_angle, m.face_angle, m.face_normal,
                          100 * kRadPerDeg, m.angle_defect, kFloor,
                          {{true, true}}, shallow);
  EXPECT_FALSE(shallow[0].corner_front);
}

TEST(TurnedSectorsTest, NoCornerWithoutFlatSectorsOrAnExcess) {
  // The bend line under crisp's floor is no crease: two creases only.
  {
    const TriMesh mesh = ToTriMesh(LouvreFoot(5));
    const MeshMeasures m = Measures(mesh);
    std::vector<Subcurve> pieces = {FootPiece(mesh)};
    MarkTurnedSectorCorners(mesh, m.face_angle, m.face_angle, m.face_normal,
                            kUpper, m.angle_defect, 4 * kRadPerDeg,
                            {{true, false}}, pieces);
    EXPECT_FALSE(pieces[0].corner_front);
  }
  const TriMesh mesh = ToTriMesh(LouvreFoot(25));
  const MeshMeasures m = Measures(mesh);
  // Curvature the creases do not account for (a smooth or noisy surface).
  std::vector<double> defect = m.angle_defect;
  for (double& d : defect) d *= 1.5;
  std::vector<Subcurve> pieces = {FootPiece(mesh)};
  MarkTurnedSectorCorners(mesh, m.face_angle, m.face_angle, m.face_normal,
                          kUpper, defect, kFloor, {{true, false}}, pieces);
  EXPECT_FALSE(pieces[0].corner_front);
  // The bend line read as a smooth-turning facet line bends the sectors.
  std::vector<double> crease = m.face_angle;
  crease[EdgeOf(mesh, 0, 4)] = 0;
  MarkTurnedSectorCorners(mesh, crease, m.face_angle, m.face_normal, kUpper,
                          m.angle_defect, kFloor, {{true, false}}, pieces);
  EXPECT_FALSE(pieces[0].corner_front);
}

// The louvred panel's 20-degree-preset export: each louvre's far-end wall
// feet (90 and 90 beside the 25-degree bend) were lost, and with them the
// wall's outline and the bend line (corner connectors, once the feet are
// corners): 495 of the 510 true edges.
TEST(TurnedSectorsTest, DetectionClosesTheLouvresFarEnds) {
  const auto mesh = ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) +
                                 "/cad_holdout12/louvred_panel_angle20.stl");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  const auto on = DetectFeatures(*mesh, DetectOptions{});
  ASSERT_TRUE(on.ok()) << on.status();
  EXPECT_EQ(on->edges.size(), 510u);
  DetectOptions off;
  off.rules.turned_sectors = false;
  const auto without = DetectFeatures(*mesh, off);
  ASSERT_TRUE(without.ok()) << without.status();
  EXPECT_EQ(without->edges.size(), 495u);
}

}  // namespace
}  // namespace ridgeline
