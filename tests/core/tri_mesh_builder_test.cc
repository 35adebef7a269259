// GCC 12 reports OpenMesh's default-constructed VectorT (deliberately left
// uninitialized) as maybe-uninitialized once add_vertex is inlined here.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "core/tri_mesh_builder.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/mesh_file_reader.h"
#include "core/mesh_intake.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"

namespace ridgeline {
namespace {

// Face f's vertices in the order add_face was given them: a face's halfedge
// is the one into its first vertex.
std::array<uint32_t, 3> FaceVertices(const TriMesh& mesh, int f) {
  auto h = mesh.halfedge_handle(TriMesh::FaceHandle(f));
  std::array<uint32_t, 3> v;
  for (int k = 0; k < 3; ++k) {
    v[k] = static_cast<uint32_t>(mesh.to_vertex_handle(h).idx());
    h = mesh.next_halfedge_handle(h);
  }
  return v;
}

// `mesh`'s vertices alone.
TriMesh VerticesOf(const TriMesh& mesh) {
  TriMesh out;
  for (auto v : mesh.vertices()) out.add_vertex(mesh.point(v));
  return out;
}

// The reference: add_face, face by face, in `mesh`'s face order.
TriMesh AddFaceCopy(const TriMesh& mesh) {
  TriMesh out = VerticesOf(mesh);
  for (int f = 0; f < static_cast<int>(mesh.n_faces()); ++f) {
    const auto v = FaceVertices(mesh, f);
    out.add_face(TriMesh::VertexHandle(v[0]), TriMesh::VertexHandle(v[1]),
                 TriMesh::VertexHandle(v[2]));
  }
  return out;
}

// Every connectivity field, element by element.
void ExpectSameConnectivity(const TriMesh& a, const TriMesh& b,
                            const std::string& name) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices()) << name;
  ASSERT_EQ(a.n_edges(), b.n_edges()) << name;
  ASSERT_EQ(a.n_faces(), b.n_faces()) << name;
  int mismatches = 0;
  for (auto v : a.vertices()) {
    mismatches += a.halfedge_handle(v) != b.halfedge_handle(v);
  }
  for (auto f : a.faces()) {
    mismatches += a.halfedge_handle(f) != b.halfedge_handle(f);
  }
  for (auto h : a.halfedges()) {
    mismatches += a.to_vertex_handle(h) != b.to_vertex_handle(h);
    mismatches += a.face_handle(h) != b.face_handle(h);
    mismatches += a.next_halfedge_handle(h) != b.next_halfedge_handle(h);
    mismatches += a.prev_halfedge_handle(h) != b.prev_halfedge_handle(h);
  }
  EXPECT_EQ(mismatches, 0) << name;
}

// Builds `mesh`'s connectivity again with BuildTriMeshConnectivity, from
// its face vertices and the joins it has.
bool Rebuild(const TriMesh& mesh, TriMesh& out) {
  const size_t nf = mesh.n_faces();
  std::vector<std::array<uint32_t, 3>> faces(nf);
  std::vector<uint32_t> joined(3 * nf, kNotJoined);
  auto side = [&](TriMesh::HalfedgeHandle h) {
    const int f = mesh.face_handle(h).idx();
    auto s = mesh.halfedge_handle(TriMesh::FaceHandle(f));
    for (uint32_t k = 0; k < 3; ++k) {
      s = mesh.next_halfedge_handle(s);
      if (s == h) return 3 * static_cast<uint32_t>(f) + k;
    }
    return kNotJoined;
  };
  for (int f = 0; f < static_cast<int>(nf); ++f) {
    faces[f] = FaceVertices(mesh, f);
    for (auto h : mesh.fh_range(TriMesh::FaceHandle(f))) {
      const auto o = mesh.opposite_halfedge_handle(h);
      if (!mesh.is_boundary(o)) joined[side(h)] = side(o);
    }
  }
  out = VerticesOf(mesh);
  return BuildTriMeshConnectivity(faces, joined, mesh.n_edges(), out);
}

std::vector<Fixture> AllFixtures() {
  std::vector<Fixture> all = CadFixtures();
  for (Fixture& f : SmoothFixtures()) all.push_back(std::move(f));
  return all;
}

TEST(TriMeshBuilderTest, MatchesAddFaceOnEveryFixture) {
  for (const Fixture& fixture : AllFixtures()) {
    const TriMesh reference = AddFaceCopy(
        BuildIntakeMesh(fixture.mesh).value().mesh);
    TriMesh rebuilt;
    ASSERT_TRUE(Rebuild(reference, rebuilt)) << fixture.name;
    ExpectSameConnectivity(reference, rebuilt, fixture.name);
  }
}

// Intake writes the connectivity itself where it can: the mesh must be the
// one add_face would have made, on clean and on messy real meshes.
TEST(TriMeshBuilderTest, IntakeMeshEqualsAddFaceMesh) {
  for (const char* file :
       {"crank.off", "fandisk.off", "rocker-arm.off", "casting.off",
        "block.off", "sphere.off", "hemisphere.off", "spot.obj",
        "plane_holes.obj", "abc_00000006.obj", "abc_00007974_5.obj",
        "1002_tray_bottom.stl", "featuretype.stl"}) {
    const auto arrays =
        ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) + "/" + file);
    ASSERT_TRUE(arrays.ok()) << file << ": " << arrays.status();
    const auto intake = BuildIntakeMesh(*arrays);
    ASSERT_TRUE(intake.ok()) << file << ": " << intake.status();
    ExpectSameConnectivity(AddFaceCopy(intake->mesh), intake->mesh, file);
  }
  for (const Fixture& fixture : AllFixtures()) {
    const auto intake = BuildIntakeMesh(fixture.mesh);
    ASSERT_TRUE(intake.ok());
    ExpectSameConnectivity(AddFaceCopy(intake->mesh), intake->mesh,
                           fixture.name);
  }
}

// Faces in random order (an STL soup) make add_face relink patches; the
// direct build must relink them the same way.
TEST(TriMeshBuilderTest, MatchesAddFaceOnShuffledFaces) {
  std::mt19937 random(20261213);
  for (Fixture fixture : {BoxWithCylinder(32), PlateWithHole(32), Sphere(24),
                          OpenSquare(12), HeightField(16)}) {
    std::shuffle(fixture.mesh.triangles.begin(), fixture.mesh.triangles.end(),
                 random);
    const auto intake = BuildIntakeMesh(fixture.mesh);
    ASSERT_TRUE(intake.ok());
    const TriMesh reference = AddFaceCopy(intake->mesh);
    ExpectSameConnectivity(reference, intake->mesh, fixture.name);
    TriMesh rebuilt;
    ASSERT_TRUE(Rebuild(reference, rebuilt)) << fixture.name;
    ExpectSameConnectivity(reference, rebuilt, fixture.name);
  }
}

// A face that add_face would refuse (a third face on an edge) makes the
// builder give up and leave the vertices alone.
TEST(TriMeshBuilderTest, GivesUpWhereAddFaceWouldRefuse) {
  TriMesh mesh;
  for (int i = 0; i < 4; ++i) mesh.add_vertex(TriMesh::Point(i, i * i, 0));
  // Two faces running the same way along 0->1: add_face refuses the
  // second (complex edge); claimed as joined, the builder must notice.
  const std::vector<std::array<uint32_t, 3>> faces = {{0, 1, 2}, {0, 1, 3}};
  std::vector<uint32_t> joined = {3, kNotJoined, kNotJoined,
                                        0, kNotJoined, kNotJoined};
  EXPECT_FALSE(BuildTriMeshConnectivity(faces, joined, 5, mesh));
  EXPECT_EQ(mesh.n_vertices(), 4u);
  EXPECT_EQ(mesh.n_edges(), 0u);
  EXPECT_EQ(mesh.n_faces(), 0u);
  for (auto v : mesh.vertices()) EXPECT_FALSE(mesh.halfedge_handle(v).is_valid());
}

}  // namespace
}  // namespace ridgeline
