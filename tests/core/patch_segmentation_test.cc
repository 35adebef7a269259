// Patch segmentation against exact truth: analytic CAD solids whose patch
// counts are known in closed form, open and non-manifold surfaces, and CAD
// meshes whose true feature curves induce the partition the detector's
// curves must reproduce face for face.
#include "core/patch_segmentation.h"

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "core/detect.h"
#include "core/feature_geometry.h"
#include "core/mesh_file_reader.h"
#include "core/mesh_intake.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/abc_ground_truth.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;

std::vector<FeatureEdge> TruthEdges(const std::set<VertexPair>& truth) {
  std::vector<FeatureEdge> edges;
  for (const auto& [a, b] : truth) edges.push_back({a, b, 90});
  return edges;
}

// SegmentPatches on the intake of `mesh`, as detection calls it.
PatchGraph Segment(const MeshArrays& mesh,
                   const std::vector<FeatureEdge>& feature_edges,
                   const std::vector<FeatureCurve>& curves = {}) {
  const absl::StatusOr<IntakeMesh> intake = BuildIntakeMesh(mesh);
  EXPECT_TRUE(intake.ok()) << intake.status();
  if (!intake.ok()) return {};
  const VertexFaces around(
      mesh, *intake,
      FeatureVertices(mesh.positions.size(), feature_edges, curves));
  return SegmentPatches(*intake, mesh, around, feature_edges, {}, curves);
}

PatchGraph TruthPatches(const Fixture& f) {
  return Segment(f.mesh, TruthEdges(f.truth.edges));
}

int64_t TotalFaces(const PatchGraph& g) {
  int64_t total = 0;
  for (const Patch& p : g.patches) total += p.faces;
  return total;
}

TEST(PatchSegmentationTest, CubeHasSixPatchesOfEqualArea) {
  const Fixture cube = Cube(4);
  const PatchGraph g = TruthPatches(cube);
  ASSERT_EQ(g.patches.size(), 6u);
  EXPECT_EQ(TotalFaces(g), static_cast<int64_t>(cube.mesh.triangles.size()));
  for (const Patch& p : g.patches) {
    EXPECT_EQ(p.faces, 32);
    EXPECT_NEAR(p.area, 4.0, 1e-12);  // [-1,1]^2.
  }
  EXPECT_EQ(g.face_patch.front(), 0);
}

TEST(PatchSegmentationTest, CylinderHasThreePatches) {
  const PatchGraph g = TruthPatches(CappedCylinder(24));
  EXPECT_EQ(g.patches.size(), 3u);
}

TEST(PatchSegmentationTest, BoxWithThroughHoleHasSevenPatches) {
  const PatchGraph g = TruthPatches(PlateWithHole(32));
  EXPECT_EQ(g.patches.size(), 7u);
}

TEST(PatchSegmentationTest, OpenSurfaceIsOnePatchBoundedByItsRim) {
  const Fixture square = OpenSquare(4);
  absl::StatusOr<DetectionResult> r = DetectFeatures(square.mesh, {});
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->patches.patches.size(), 1u);
  EXPECT_NEAR(r->patches.patches[0].area, 1.0, 1e-12);
  EXPECT_EQ(r->patches.patches[0].curves.size(), r->curves.size());
  EXPECT_EQ(r->patches.patches[0].corners.size(), r->corners.size());
  for (const auto& sides : r->patches.curve_patches) {
    EXPECT_THAT(sides, ElementsAre(0u));
  }
}

TEST(PatchSegmentationTest, CurveWithFreeEndDoesNotCut) {
  // The crease fades out inside the surface: both its sides are one patch.
  const Fixture field = HeightField(16);
  absl::StatusOr<DetectionResult> r = DetectFeatures(field.mesh, {});
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_GE(r->curves.size(), 2u);
  EXPECT_EQ(r->patches.patches.size(), 1u);
}

TEST(PatchSegmentationTest, NonManifoldEdgeSeparatesItsSheets) {
  // Three triangles on the edge (0, 1) and nothing else: three patches,
  // each of one face, the edge's curve touching all three.
  MeshArrays book;
  book.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  book.triangles = {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}};
  const std::vector<FeatureEdge> none;
  PatchGraph g = Segment(book, none);
  EXPECT_THAT(g.face_patch, ElementsAre(0, 1, 2));
  FeatureCurve spine;
  spine.vertices = {0, 1};
  g = Segment(book, none, {spine});
  EXPECT_THAT(g.curve_patches[0], ElementsAre(0u, 1u, 2u));
}

TEST(PatchSegmentationTest, RepeatedAndDuplicateFacesFollowIntake) {
  MeshArrays m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 1, 2}, {2, 1, 0}};
  const PatchGraph g = Segment(m, {});
  // Face 3 repeats face 0's vertices: it takes face 0's patch and does not
  // make edge (0, 2) non-manifold; face 2 is not represented.
  EXPECT_THAT(g.face_patch, ElementsAre(0, 0, -1, 0));
  ASSERT_EQ(g.patches.size(), 1u);
  EXPECT_EQ(g.patches[0].faces, 3);
  EXPECT_NEAR(g.patches[0].area, 1.0, 1e-12);
}

// Every vertex's row holds exactly its faces without a repeated index,
// ascending: read from the intake mesh when intake dropped no copy (also
// where it split a vertex, and where it renumbered the mesh), from the
// arrays when it did.
TEST(VertexFacesTest, RowsAreEachVertexsFacesAscending) {
  MeshArrays book;  // A non-manifold edge: intake splits its ends.
  book.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  book.triangles = {{0, 1, 2}, {0, 1, 3}, {1, 0, 4}, {2, 2, 3}};
  MeshArrays copies = book;  // A later copy: intake drops it.
  copies.triangles.push_back({2, 1, 0});
  for (const MeshArrays& m :
       {book, copies, ShuffledMesh(Cube(3).mesh, 7, nullptr)}) {
    const absl::StatusOr<IntakeMesh> intake = BuildIntakeMesh(m);
    ASSERT_TRUE(intake.ok()) << intake.status();
    const VertexFaces around(m, *intake,
                             std::vector<uint8_t>(m.positions.size(), 1));
    for (uint32_t v = 0; v < m.positions.size(); ++v) {
      std::vector<uint32_t> want, got;
      for (uint32_t f = 0; f < m.triangles.size(); ++f) {
        const auto& t = m.triangles[f];
        const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
        if (!repeated && (t[0] == v || t[1] == v || t[2] == v)) {
          want.push_back(f);
        }
      }
      around.ForEachFaceAt(v, [&](uint32_t f) { got.push_back(f); });
      EXPECT_EQ(got, want) << "vertex " << v;
    }
  }
}

// A corner on no curve (a tip) belongs to the patch round it.
TEST(PatchSegmentationTest, TipCornerBelongsToItsPatch) {
  const MeshArrays& m = OpenSquare(4).mesh;
  const absl::StatusOr<IntakeMesh> intake = BuildIntakeMesh(m);
  ASSERT_TRUE(intake.ok()) << intake.status();
  uint32_t middle = 0;  // The vertex nearest the middle: inside the patch.
  auto off = [&](uint32_t v) {
    return std::hypot(m.positions[v][0] - 0.5, m.positions[v][1] - 0.5);
  };
  for (uint32_t v = 0; v < m.positions.size(); ++v) {
    if (off(v) < off(middle)) middle = v;
  }
  const std::vector<Corner> corners = {Corner{middle, 0, CornerKind::kTip}};
  const VertexFaces around(
      m, *intake, FeatureVertices(m.positions.size(), {}, {}, corners));
  const PatchGraph g = SegmentPatches(*intake, m, around, {}, corners, {});
  ASSERT_EQ(g.patches.size(), 1u);
  EXPECT_THAT(g.patches[0].corners, ElementsAre(0u));
}

// A Moebius strip of 24 quads: intake cuts it where orientation conflicts,
// but that edge still has exactly two faces, so the strip is one patch.
TEST(PatchSegmentationTest, OrientationCutDoesNotSplitAPatch) {
  constexpr int kQuads = 24;
  MeshArrays strip;
  for (int i = 0; i < kQuads; ++i) {
    const double t = 2 * M_PI * i / kQuads;
    for (double w : {-0.3, 0.3}) {
      const double r = 1 + w * std::cos(t / 2);
      strip.positions.push_back(
          {r * std::cos(t), r * std::sin(t), w * std::sin(t / 2)});
    }
  }
  for (uint32_t i = 0; i < kQuads; ++i) {
    const uint32_t a = 2 * i, b = 2 * i + 1;
    // Past the last quad the strip comes back turned over.
    const bool last = i + 1 == kQuads;
    const uint32_t c = last ? 0 : 2 * i + 3, d = last ? 1 : 2 * i + 2;
    strip.triangles.push_back({a, b, c});
    strip.triangles.push_back({a, c, d});
  }
  const absl::StatusOr<IntakeMesh> intake = BuildIntakeMesh(strip);
  ASSERT_TRUE(intake.ok()) << intake.status();
  ASSERT_EQ(intake->report.non_orientable_components, 1);
  ASSERT_GT(intake->report.orientation_cut_edges, 0);
  const PatchGraph g = Segment(strip, {});
  ASSERT_EQ(g.patches.size(), 1u);
  EXPECT_EQ(g.patches[0].faces, 2 * kQuads);
}

// The detector's patches are the truth's, face for face, wherever its
// curves are exact.
void ExpectTruePartition(const MeshArrays& mesh,
                         const std::set<VertexPair>& truth,
                         const std::string& name, size_t expected_patches) {
  absl::StatusOr<DetectionResult> r = DetectFeatures(mesh, {});
  ASSERT_TRUE(r.ok()) << name << ": " << r.status();
  const PatchGraph want = Segment(mesh, TruthEdges(truth));
  EXPECT_EQ(want.patches.size(), expected_patches) << name;
  EXPECT_EQ(r->patches.patches.size(), want.patches.size()) << name;
  EXPECT_TRUE(r->patches.face_patch == want.face_patch) << name;
}

TEST(PatchSegmentationTest, DetectedPatchesAreTheTruePartitionOnAnalyticCad) {
  ExpectTruePartition(Cube(6).mesh, Cube(6).truth.edges, "cube", 6);
  const Fixture cylinder = CappedCylinder(32);
  ExpectTruePartition(cylinder.mesh, cylinder.truth.edges, "cylinder", 3);
  const Fixture plate = PlateWithHole(32);
  ExpectTruePartition(plate.mesh, plate.truth.edges, "plate_with_hole", 7);
  const Fixture tower = BoxWithCylinder(32);
  ExpectTruePartition(tower.mesh, tower.truth.edges, "box_with_cylinder", 8);
}

void ExpectTruePartitionOnAbc(const std::string& name, AbcEdgeSource source) {
  const std::string base = std::string(RIDGELINE_TEST_DATA_DIR) + "/" + name;
  absl::StatusOr<MeshArrays> mesh = ReadMeshFile(base + ".obj");
  ASSERT_TRUE(mesh.ok()) << mesh.status();
  absl::StatusOr<AbcGroundTruth> gt =
      ReadAbcGroundTruth(base + ".yml", base + ".fea", source, *mesh);
  ASSERT_TRUE(gt.ok()) << gt.status();
  const PatchGraph want = Segment(*mesh, TruthEdges(gt->truth.edges));
  absl::StatusOr<DetectionResult> r = DetectFeatures(*mesh, {});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_GT(want.patches.size(), 1u) << name;
  EXPECT_EQ(r->patches.patches.size(), want.patches.size()) << name;
  EXPECT_TRUE(r->patches.face_patch == want.face_patch) << name;
}

// abc_00007974_5 is left out: there the detector finds curves the truth
// does not have (31 patches against 16), which is detection's accuracy,
// not the segmentation's.
TEST(PatchSegmentationTest, DetectedPatchesAreTheTruePartitionOnAbcModel) {
  ExpectTruePartitionOnAbc("abc_00000006", AbcEdgeSource::kCurveVertices);
}

TEST(FeatureGeometryTest, CubeCurvesAreConvexWithTheirLengths) {
  const Fixture cube = Cube(4);
  absl::StatusOr<DetectionResult> r = DetectFeatures(cube.mesh, {});
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->curve_geometry.size(), 12u);
  for (const CurveGeometry& g : r->curve_geometry) {
    EXPECT_EQ(g.sign, CurveSign::kConvex);
    EXPECT_NEAR(g.length, 2.0, 1e-12);
  }
  for (size_t i = 0; i < r->corners.size(); ++i) {
    for (double x : r->corner_positions[i])
      EXPECT_NEAR(std::fabs(x), 1.0, 1e-12);
  }
  for (int32_t c : r->feature_edge_curves) EXPECT_GE(c, 0);
  // Every cube patch is bounded by 4 curves and has 4 corners.
  for (const Patch& p : r->patches.patches) {
    EXPECT_EQ(p.curves.size(), 4u);
    EXPECT_EQ(p.corners.size(), 4u);
  }
}

TEST(FeatureGeometryTest, InwardOrientationKeepsTheSign) {
  Fixture cube = Cube(2);
  for (auto& t : cube.mesh.triangles) std::swap(t[1], t[2]);
  absl::StatusOr<DetectionResult> r = DetectFeatures(cube.mesh, {});
  ASSERT_TRUE(r.ok()) << r.status();
  for (const CurveGeometry& g : r->curve_geometry)
    EXPECT_EQ(g.sign, CurveSign::kConvex);
}

TEST(FeatureGeometryTest, BaseOfAStandingCylinderIsConcave) {
  const Fixture tower = BoxWithCylinder(32);
  absl::StatusOr<DetectionResult> r = DetectFeatures(tower.mesh, {});
  ASSERT_TRUE(r.ok()) << r.status();
  int concave = 0;
  for (const CurveGeometry& g : r->curve_geometry)
    concave += g.sign == CurveSign::kConcave;
  EXPECT_EQ(concave,
            1);  // The base loop; the 12 box edges and the rim are ridges.
}

}  // namespace
}  // namespace ridgeline
