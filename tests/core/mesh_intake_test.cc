#include "core/mesh_intake.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/locality_order.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

// A regular-ish tetrahedron, outward oriented, its vertices offset by
// `first` in a shared position list.
void AddTetrahedron(MeshArrays& m, std::array<double, 3> at) {
  const uint32_t b = static_cast<uint32_t>(m.positions.size());
  m.positions.push_back({at[0], at[1], at[2]});
  m.positions.push_back({at[0] + 1, at[1], at[2]});
  m.positions.push_back({at[0], at[1] + 1, at[2]});
  m.positions.push_back({at[0], at[1], at[2] + 1});
  m.triangles.push_back({b + 0, b + 2, b + 1});
  m.triangles.push_back({b + 0, b + 1, b + 3});
  m.triangles.push_back({b + 0, b + 3, b + 2});
  m.triangles.push_back({b + 1, b + 2, b + 3});
}

MeshArrays Tetrahedron() {
  MeshArrays m;
  AddTetrahedron(m, {0, 0, 0});
  return m;
}

// The unit cube's 8 corners (index x + 2y + 4z) and 12 outward triangles.
MeshArrays Cube() {
  MeshArrays m;
  for (int i = 0; i < 8; ++i) {
    m.positions.push_back(
        {double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  }
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                 {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                 {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

// Input ids of a mesh face's corners, in the mesh's order.
std::array<uint32_t, 3> InputCorners(const IntakeMesh& in, int face) {
  std::array<uint32_t, 3> ids;
  int k = 0;
  for (auto v : in.mesh.fv_range(OpenMesh::FaceHandle(face))) {
    ids[k++] = in.input_vertex[v.idx()];
  }
  return ids;
}

// True when b is a cyclic rotation of a (same orientation).
bool SameCycle(const std::array<uint32_t, 3>& a,
               const std::array<uint32_t, 3>& b) {
  for (int r = 0; r < 3; ++r) {
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) {
      return true;
    }
  }
  return false;
}

// The half-edge structure is what OpenMesh's own add_face would leave:
// next/prev/opposite consistent, faces are triangles, boundary halfedges
// form loops, a boundary vertex's halfedge is its outgoing boundary one,
// and circulating each vertex visits each of its faces once.
void ExpectValidConnectivity(const TriMesh& mesh) {
  for (auto h : mesh.halfedges()) {
    ASSERT_EQ(mesh.next_halfedge_handle(mesh.prev_halfedge_handle(h)), h);
    ASSERT_EQ(mesh.opposite_halfedge_handle(mesh.opposite_halfedge_handle(h)),
              h);
    ASSERT_EQ(mesh.from_vertex_handle(mesh.next_halfedge_handle(h)),
              mesh.to_vertex_handle(h));
    ASSERT_NE(mesh.from_vertex_handle(h), mesh.to_vertex_handle(h));
    if (mesh.is_boundary(h)) continue;
    ASSERT_EQ(mesh.face_handle(mesh.next_halfedge_handle(h)),
              mesh.face_handle(h));
    ASSERT_EQ(mesh.next_halfedge_handle(
                  mesh.next_halfedge_handle(mesh.next_halfedge_handle(h))),
              h);
  }
  std::vector<int> corners(mesh.n_vertices(), 0);
  for (auto f : mesh.faces()) {
    ASSERT_EQ(mesh.face_handle(mesh.halfedge_handle(f)), f);
    for (auto v : mesh.fv_range(f)) ++corners[v.idx()];
  }
  for (auto v : mesh.vertices()) {
    auto h = mesh.halfedge_handle(v);
    ASSERT_TRUE(h.is_valid());
    ASSERT_EQ(mesh.from_vertex_handle(h), v);
    bool boundary = false;
    int faces = 0;
    for (auto vf : mesh.vf_range(v)) {
      (void)vf;
      ++faces;
    }
    for (auto out : mesh.voh_range(v)) boundary |= mesh.is_boundary(out);
    EXPECT_EQ(faces, corners[v.idx()]) << "vertex " << v.idx();
    EXPECT_EQ(mesh.is_boundary(h), boundary) << "vertex " << v.idx();
    EXPECT_TRUE(mesh.is_manifold(v)) << "vertex " << v.idx();
  }
}

void ExpectMapsBack(const MeshArrays& arrays, const IntakeMesh& in) {
  ExpectValidConnectivity(in.mesh);
  ASSERT_EQ(in.input_vertex.size(), in.mesh.n_vertices());
  ASSERT_EQ(in.input_face.size(), in.mesh.n_faces());
  ASSERT_EQ(in.zero_area_face.size(), in.mesh.n_faces());
  ASSERT_EQ(in.normal_source_face.size(), in.mesh.n_faces());
  ASSERT_EQ(in.non_manifold_edge.size(), in.mesh.n_edges());
  // Intake recentres on the bounding box's centre.
  const std::array<double, 3> c = BoundingBoxCentre(arrays);
  for (auto v : in.mesh.vertices()) {
    const auto& p = arrays.positions[in.input_vertex[v.idx()]];
    EXPECT_EQ(in.mesh.point(v),
              TriMesh::Point(p[0] - c[0], p[1] - c[1], p[2] - c[2]));
  }
  for (auto f : in.mesh.faces()) {
    std::array<uint32_t, 3> t = arrays.triangles[in.input_face[f.idx()]];
    std::array<uint32_t, 3> r = {t[0], t[2], t[1]};
    const auto got = InputCorners(in, f.idx());
    EXPECT_TRUE(SameCycle(t, got) || SameCycle(r, got)) << "face " << f.idx();
  }
  EXPECT_EQ(in.report.detached_faces, 0);
  EXPECT_EQ(in.report.mesh_vertices, int64_t(in.mesh.n_vertices()));
  EXPECT_EQ(in.report.mesh_faces, int64_t(in.mesh.n_faces()));
}

TEST(MeshIntakeTest, CleanTetrahedronGetsIdentityMaps) {
  const MeshArrays arrays = Tetrahedron();
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  EXPECT_EQ(in->mesh.n_vertices(), 4u);
  EXPECT_EQ(in->mesh.n_faces(), 4u);
  for (uint32_t i = 0; i < 4; ++i) {
    EXPECT_EQ(in->input_vertex[i], i);
    EXPECT_EQ(in->input_face[i], i);
    EXPECT_TRUE(SameCycle(arrays.triangles[i], InputCorners(*in, i)));
  }
  const IntakeReport& r = in->report;
  EXPECT_EQ(r.input_vertices, 4);
  EXPECT_EQ(r.input_faces, 4);
  EXPECT_EQ(r.unreferenced_vertices + r.repeated_index_faces +
                r.zero_area_faces + r.duplicate_faces + r.flipped_faces +
                r.non_orientable_components + r.orientation_cut_edges +
                r.non_manifold_edges + r.non_manifold_vertices +
                r.split_vertex_copies + r.boundary_edges,
            0);
  EXPECT_EQ(r.components, 1);
  EXPECT_GT(SignedVolume(in->mesh), 0);
}

TEST(MeshIntakeTest, RejectsEmptyFaceList) {
  MeshArrays arrays = Tetrahedron();
  arrays.triangles.clear();
  auto in = BuildIntakeMesh(arrays);
  EXPECT_EQ(in.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(MeshIntakeTest, NonFiniteCoordinateNamesTheFirstBadVertex) {
  MeshArrays arrays = Tetrahedron();
  arrays.positions[3][1] = std::numeric_limits<double>::infinity();
  arrays.positions[2][0] = std::numeric_limits<double>::quiet_NaN();
  auto in = BuildIntakeMesh(arrays);
  ASSERT_EQ(in.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(in.status().message(), HasSubstr("vertex 2 "));
}

TEST(MeshIntakeTest, OutOfRangeIndexNamesTheFace) {
  MeshArrays arrays = Tetrahedron();
  arrays.triangles[2][1] = 4;
  arrays.triangles[3][0] = 99;
  auto in = BuildIntakeMesh(arrays);
  ASSERT_EQ(in.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(in.status().message(), HasSubstr("face 2 "));
  EXPECT_THAT(in.status().message(), HasSubstr("index 4"));
}

TEST(MeshIntakeTest, RepeatedIndexFacesAreCountedAndSkipped) {
  MeshArrays arrays = Tetrahedron();
  arrays.triangles.push_back({1, 1, 2});
  arrays.triangles.push_back({3, 0, 3});
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  EXPECT_EQ(in->report.repeated_index_faces, 2);
  EXPECT_EQ(in->report.first_repeated_index_face, 4);
  EXPECT_EQ(in->mesh.n_faces(), 4u);
  EXPECT_EQ(in->report.boundary_edges, 0);
}

TEST(MeshIntakeTest, ZeroAreaFaceIsKeptAndBorrowsANeighbourNormal) {
  // Two triangles over a segment 0-2-1 whose midpoint 2 lies on it, closed
  // below by the zero-area face (0, 1, 2).
  MeshArrays arrays;
  arrays.positions = {{0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  arrays.triangles = {{0, 2, 3}, {2, 1, 3}, {0, 1, 2}};
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  EXPECT_EQ(in->report.zero_area_faces, 1);
  EXPECT_EQ(in->report.first_zero_area_face, 2);
  EXPECT_EQ(in->mesh.n_faces(), 3u);
  EXPECT_EQ(in->zero_area_face, (std::vector<bool>{false, false, true}));
  EXPECT_EQ(in->normal_source_face[0], 0u);
  EXPECT_EQ(in->normal_source_face[1], 1u);
  EXPECT_EQ(in->normal_source_face[2], 0u);  // First seed to reach it.
  EXPECT_EQ(in->report.flipped_faces, 0);
  EXPECT_EQ(in->report.boundary_edges, 3);
}

TEST(MeshIntakeTest, CoincidentCornersAreZeroArea) {
  MeshArrays arrays = Tetrahedron();
  arrays.positions.push_back(arrays.positions[1]);  // Vertex 4 == vertex 1.
  arrays.triangles.push_back({1, 4, 2});
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  EXPECT_EQ(in->report.zero_area_faces, 1);
  EXPECT_EQ(in->report.first_zero_area_face, 4);
  EXPECT_TRUE(in->zero_area_face[4]);
  EXPECT_EQ(in->report.non_manifold_edges, 1);  // Edge 1-2 now has 3 faces.
}

TEST(MeshIntakeTest, AComponentWithNoAreaKeepsItsOwnFaces) {
  MeshArrays arrays;
  arrays.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  arrays.triangles = {{0, 1, 2}};
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  EXPECT_TRUE(in->zero_area_face[0]);
  EXPECT_EQ(in->normal_source_face[0], 0u);
}

TEST(MeshIntakeTest, DuplicateFacesInEitherOrientationAreCounted) {
  MeshArrays arrays = Tetrahedron();
  arrays.triangles.push_back(arrays.triangles[1]);     // Same order.
  arrays.triangles.push_back({arrays.triangles[2][1],  // Rotated.
                              arrays.triangles[2][2], arrays.triangles[2][0]});
  arrays.triangles.push_back({arrays.triangles[3][0],  // Reversed.
                              arrays.triangles[3][2], arrays.triangles[3][1]});
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  EXPECT_EQ(in->report.duplicate_faces, 3);
  EXPECT_EQ(in->report.first_duplicate_face, 4);
  EXPECT_EQ(in->mesh.n_faces(), 4u);
  EXPECT_EQ(in->report.non_manifold_edges, 0);
  EXPECT_EQ(in->report.boundary_edges, 0);
}

TEST(MeshIntakeTest, TwelveOppositeDuplicatesLikeCrank) {
  // An open 5x5 grid of 50 triangles with 12 of them repeated reversed at
  // the end, as in crank.off: only the first copies are represented.
  MeshArrays arrays;
  for (int j = 0; j <= 5; ++j) {
    for (int i = 0; i <= 5; ++i)
      arrays.positions.push_back({double(i), double(j), 0});
  }
  for (uint32_t j = 0; j < 5; ++j) {
    for (uint32_t i = 0; i < 5; ++i) {
      const uint32_t a = j * 6 + i;
      arrays.triangles.push_back({a, a + 1, a + 7});
      arrays.triangles.push_back({a, a + 7, a + 6});
    }
  }
  for (int f = 0; f < 12; ++f) {
    const auto t = arrays.triangles[f * 4];
    arrays.triangles.push_back({t[0], t[2], t[1]});
  }
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  EXPECT_EQ(in->report.duplicate_faces, 12);
  EXPECT_EQ(in->report.first_duplicate_face, 50);
  EXPECT_EQ(in->mesh.n_faces(), 50u);
  EXPECT_EQ(in->report.non_manifold_edges, 0);
  EXPECT_EQ(in->report.flipped_faces, 0);
  EXPECT_EQ(in->report.boundary_edges, 20);
}

TEST(MeshIntakeTest, FlippedFaceInACubeIsReoriented) {
  MeshArrays arrays = Cube();
  std::swap(arrays.triangles[7][1], arrays.triangles[7][2]);
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  EXPECT_EQ(in->report.flipped_faces, 1);
  EXPECT_EQ(in->report.non_orientable_components, 0);
  EXPECT_EQ(in->report.orientation_cut_edges, 0);
  EXPECT_EQ(in->report.boundary_edges, 0);
  EXPECT_EQ(in->report.split_vertex_copies, 0);
  EXPECT_EQ(in->mesh.n_vertices(), 8u);
  EXPECT_GT(SignedVolume(in->mesh), 0);
  for (int f = 0; f < 12; ++f) {
    EXPECT_EQ(SameCycle(arrays.triangles[f], InputCorners(*in, f)), f != 7)
        << "face " << f;
  }
}

TEST(MeshIntakeTest, MoebiusStripIsCutNotDropped) {
  constexpr int kSegments = 8;
  MeshArrays arrays;
  for (int i = 0; i < kSegments; ++i) {
    const double t = 2 * M_PI * i / kSegments;
    for (double s : {0.3, -0.3}) {
      const double r = 1 + s * std::cos(t / 2);
      arrays.positions.push_back(
          {r * std::cos(t), r * std::sin(t), s * std::sin(t / 2)});
    }
  }
  for (uint32_t i = 0; i < kSegments; ++i) {
    const uint32_t top = 2 * i, bottom = 2 * i + 1;
    // Across the seam the strip comes back upside down.
    const bool seam = i + 1 == kSegments;
    const uint32_t next_top = seam ? 1 : 2 * (i + 1);
    const uint32_t next_bottom = seam ? 0 : 2 * (i + 1) + 1;
    arrays.triangles.push_back({top, bottom, next_bottom});
    arrays.triangles.push_back({top, next_bottom, next_top});
  }
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  const IntakeReport& r = in->report;
  EXPECT_EQ(r.non_orientable_components, 1);
  EXPECT_EQ(r.orientation_cut_edges, 1);
  EXPECT_EQ(in->mesh.n_faces(), 2u * kSegments);
  EXPECT_EQ(r.boundary_edges, 2 * kSegments + 2);  // Rim + both cut sides.
  EXPECT_EQ(r.split_vertex_copies, 2);             // The cut edge's ends.
  EXPECT_EQ(r.non_manifold_vertices, 0);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_EQ(r.components, 1);
  EXPECT_LE(r.flipped_faces, kSegments);  // The minority side of the cut.
}

TEST(MeshIntakeTest, TwoCubesSharingAnEdgeAreSplitAlongIt) {
  MeshArrays arrays = Cube();
  // The second cube, [1,2]x[1,2]x[0,1], reuses vertices 3 = (1,1,0) and
  // 7 = (1,1,1): the edge 3-7 gets four faces.
  const MeshArrays second = Cube();
  std::vector<uint32_t> map(8);
  for (uint32_t i = 0; i < 8; ++i) {
    const auto& p = second.positions[i];
    if (p[0] == 0 && p[1] == 0) {
      map[i] = p[2] == 0 ? 3 : 7;
    } else {
      map[i] = static_cast<uint32_t>(arrays.positions.size());
      arrays.positions.push_back({p[0] + 1, p[1] + 1, p[2]});
    }
  }
  for (const auto& t : second.triangles) {
    arrays.triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
  }
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  const IntakeReport& r = in->report;
  EXPECT_EQ(r.non_manifold_edges, 1);
  EXPECT_EQ(r.non_manifold_vertices, 2);
  EXPECT_EQ(r.split_vertex_copies, 2);
  EXPECT_EQ(in->mesh.n_vertices(), 16u);
  EXPECT_EQ(in->mesh.n_faces(), 24u);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.flipped_faces, 0);
  // Each cube keeps its own copy of the edge, closed over its own two faces.
  EXPECT_EQ(r.boundary_edges, 0);
  int flagged = 0;
  for (auto e : in->mesh.edges()) {
    if (!in->non_manifold_edge[e.idx()]) continue;
    ++flagged;
    auto h = in->mesh.halfedge_handle(e, 0);
    const uint32_t a = in->input_vertex[in->mesh.from_vertex_handle(h).idx()];
    const uint32_t b = in->input_vertex[in->mesh.to_vertex_handle(h).idx()];
    EXPECT_EQ(std::min(a, b), 3u);
    EXPECT_EQ(std::max(a, b), 7u);
  }
  EXPECT_EQ(flagged, 2);
  EXPECT_GT(SignedVolume(in->mesh), 0);
}

TEST(MeshIntakeTest, FinOnATetrahedronEdgeIsHeld) {
  MeshArrays arrays = Tetrahedron();
  arrays.positions.push_back({1, 1, -1});
  arrays.triangles.push_back({1, 2, 4});  // Third face on edge 1-2.
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  const IntakeReport& r = in->report;
  EXPECT_EQ(r.non_manifold_edges, 1);
  EXPECT_EQ(in->mesh.n_faces(), 5u);
  EXPECT_EQ(r.split_vertex_copies, 2);  // The fin's own copies of 1 and 2.
  EXPECT_EQ(r.boundary_edges, 3);       // The fin's three sides.
  int flagged = 0;
  for (auto e : in->mesh.edges()) flagged += in->non_manifold_edge[e.idx()];
  EXPECT_EQ(flagged, 2);
}

TEST(MeshIntakeTest, TwoTetrahedraSharingAVertexAreSplitThere) {
  MeshArrays arrays = Tetrahedron();
  AddTetrahedron(arrays, {1, 0, 0});  // Its vertex 4 sits on vertex 1.
  for (auto& t : arrays.triangles) {
    for (auto& v : t) {
      if (v == 4) v = 1;
    }
  }
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  const IntakeReport& r = in->report;
  EXPECT_EQ(r.non_manifold_vertices, 1);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_EQ(r.split_vertex_copies, 1);
  EXPECT_EQ(r.unreferenced_vertices, 1);  // Old vertex 4.
  EXPECT_EQ(in->mesh.n_vertices(), 8u);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.boundary_edges, 0);
  int copies_of_1 = 0;
  for (uint32_t iv : in->input_vertex) copies_of_1 += iv == 1;
  EXPECT_EQ(copies_of_1, 2);
}

TEST(MeshIntakeTest, UnreferencedVerticesAreCountedAndLeftOut) {
  MeshArrays arrays;
  arrays.positions = {{9, 9, 9}, {0, 0, 0}, {1, 0, 0}, {7, 7, 7},
                      {0, 1, 0}, {0, 0, 1}, {8, 8, 8}};
  arrays.triangles = {{1, 4, 2}, {1, 2, 5}, {1, 5, 4}, {2, 4, 5}};
  auto in = BuildIntakeMesh(arrays);
  ASSERT_TRUE(in.ok()) << in.status();
  ExpectMapsBack(arrays, *in);
  EXPECT_EQ(in->report.unreferenced_vertices, 3);
  EXPECT_EQ(in->input_vertex, (std::vector<uint32_t>{1, 2, 4, 5}));
  EXPECT_EQ(in->mesh.n_vertices(), 4u);
}

TEST(MeshIntakeTest, PassedDeadlineIsReported) {
  const StopToken stop(absl::Now() - absl::Seconds(1));
  auto in = BuildIntakeMesh(Cube(), &stop);
  EXPECT_EQ(in.status().code(), absl::StatusCode::kDeadlineExceeded);
}

TEST(MeshIntakeTest, StopTokenCancels) {
  StopToken stop;
  stop.RequestStop();
  auto in = BuildIntakeMesh(Cube(), &stop);
  EXPECT_EQ(in.status().code(), absl::StatusCode::kCancelled);
}

}  // namespace
}  // namespace ridgeline
