// Intake on the real meshes of tests/data: the figures tests/data/README.md
// gives for them, recomputed through ReadMeshFile + BuildIntakeMesh.

#include <string>

#include "core/mesh_file_reader.h"
#include "core/mesh_intake.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

const std::string kData = RIDGELINE_TEST_DATA_DIR;

struct Expected {
  const char* file;
  int64_t vertices;
  int64_t faces;
  int64_t boundary_edges;
};

TEST(MeshIntakeRealTest, CleanMeshesMatchSources) {
  for (const Expected& e :
       {Expected{"fandisk.off", 6475, 12946, 0},
        Expected{"block.off", 2132, 4272, 0},
        Expected{"casting.off", 5096, 10224, 0},
        Expected{"rocker-arm.off", 10044, 20088, 0},
        Expected{"abc_00000006.obj", 16332, 32664, 0},
        Expected{"abc_00000006_onshape_meters.stl", 516, 1032, 0},
        Expected{"abc_00007974_5.obj", 7845, 15702, 0},
        Expected{"featuretype.stl", 1722, 3476, 0},
        Expected{"1002_tray_bottom.stl", 2216, 4520, 0},
        Expected{"sphere.off", 16070, 32136, 0},
        Expected{"spot.obj", 11533, 23062, 0},
        Expected{"hemisphere.off", 1861, 3600, 120},
        Expected{"plane_holes.obj", 8519, 16747, 341}}) {
    SCOPED_TRACE(e.file);
    auto arrays = ReadMeshFile(kData + "/" + e.file);
    ASSERT_TRUE(arrays.ok()) << arrays.status();
    auto in = BuildIntakeMesh(*arrays);
    ASSERT_TRUE(in.ok()) << in.status();
    const IntakeReport& r = in->report;
    EXPECT_EQ(r.input_vertices, e.vertices);
    EXPECT_EQ(r.input_faces, e.faces);
    EXPECT_EQ(r.mesh_vertices, e.vertices);
    EXPECT_EQ(r.mesh_faces, e.faces);
    EXPECT_EQ(r.boundary_edges, e.boundary_edges);
    EXPECT_EQ(r.components, 1);
    EXPECT_EQ(r.repeated_index_faces + r.zero_area_faces + r.duplicate_faces +
                  r.flipped_faces + r.non_orientable_components +
                  r.non_manifold_edges + r.non_manifold_vertices +
                  r.unreferenced_vertices + r.detached_faces,
              0);
  }
}

// Without the tolerance weld featuretype.stl has 2,010 vertices and 576
// crack edges; ReadMeshFile welds it closed.
TEST(MeshIntakeRealTest, FeaturetypeIsClosedOnlyAfterTheWeld) {
  MeshFileInfo info;
  auto arrays = ReadMeshFile(kData + "/featuretype.stl", &info);
  ASSERT_TRUE(arrays.ok()) << arrays.status();
  EXPECT_EQ(info.reader_vertices, 2010);
  EXPECT_EQ(info.welded_vertices, 2010 - 1722);
}

// crank.off: 12 pairs of opposite duplicate facets, each pair hinged on two
// surface edges. The later copies are not represented; each kept copy
// leaves its two hinge edges with three faces (24 non-manifold edges, as
// tests/data/README.md counts them) and becomes a loose triangle of its own.
TEST(MeshIntakeRealTest, CrankDuplicatesAndNonManifoldEdges) {
  auto arrays = ReadMeshFile(kData + "/crank.off");
  ASSERT_TRUE(arrays.ok()) << arrays.status();
  auto in = BuildIntakeMesh(*arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  const IntakeReport& r = in->report;
  EXPECT_EQ(r.input_faces, 100028);
  EXPECT_EQ(r.duplicate_faces, 12);
  EXPECT_GE(r.first_duplicate_face, 99999);
  EXPECT_EQ(r.mesh_faces, 100028 - 12);
  EXPECT_EQ(r.non_manifold_edges, 24);
  EXPECT_EQ(r.components, 1 + 12);
  EXPECT_EQ(r.detached_faces, 0);
  int flagged = 0;
  for (bool nm : in->non_manifold_edge) flagged += nm;
  EXPECT_EQ(flagged, 24 * 3);  // Every face's copy of every hinge edge.
}

}  // namespace
}  // namespace ridgeline
