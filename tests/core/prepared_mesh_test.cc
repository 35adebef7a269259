#include "core/prepared_mesh.h"

#include <cmath>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/detect.h"
#include "core/feature_matching.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<std::string> StageNames(const std::vector<StageTiming>& timings) {
  std::vector<std::string> names;
  for (const StageTiming& t : timings) names.push_back(t.stage);
  return names;
}

// Everything of a detection but its wall times.
void ExpectSameDetection(const DetectionResult& x, const DetectionResult& y) {
  ASSERT_EQ(x.edges.size(), y.edges.size());
  for (size_t i = 0; i < x.edges.size(); ++i) {
    EXPECT_EQ(
        std::tie(x.edges[i].v0, x.edges[i].v1, x.edges[i].face_angle_deg),
        std::tie(y.edges[i].v0, y.edges[i].v1, y.edges[i].face_angle_deg));
  }
  ASSERT_EQ(x.corners.size(), y.corners.size());
  for (size_t i = 0; i < x.corners.size(); ++i) {
    EXPECT_EQ(std::tie(x.corners[i].vertex, x.corners[i].rank),
              std::tie(y.corners[i].vertex, y.corners[i].rank));
    EXPECT_EQ(x.corners[i].kind, y.corners[i].kind);
  }
  ASSERT_EQ(x.curves.size(), y.curves.size());
  for (size_t i = 0; i < x.curves.size(); ++i) {
    EXPECT_EQ(x.curves[i].vertices, y.curves[i].vertices);
  }
  EXPECT_EQ(x.stats.seeds, y.stats.seeds);
  EXPECT_EQ(x.stats.strong_edges, y.stats.strong_edges);
  EXPECT_EQ(x.stats.dropped_short, y.stats.dropped_short);
  EXPECT_EQ(x.stats.merges, y.stats.merges);
  EXPECT_EQ(x.intake.mesh_faces, y.intake.mesh_faces);
  EXPECT_EQ(x.patches.patches.size(), y.patches.patches.size());
  EXPECT_EQ(StageNames(x.timings), StageNames(y.timings));
}

TEST(PrepareMeshTest, BuildsIntakeAndMeasuresOfTheArrays) {
  const Fixture cube = Cube(3);
  absl::StatusOr<PreparedMesh> prepared = PrepareMesh(cube.mesh);
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  EXPECT_EQ(prepared->arrays, &cube.mesh);
  const TriMesh& mesh = prepared->intake->mesh;
  EXPECT_EQ(mesh.n_faces(), cube.mesh.triangles.size());
  EXPECT_EQ(prepared->measures.face_angle.size(), mesh.n_edges());
  EXPECT_EQ(prepared->measures.angle_defect.size(), mesh.n_vertices());
  EXPECT_THAT(StageNames(prepared->timings), ElementsAre("intake", "measures"));
  // A cube's edges fold by 90 degrees: the measures are of this mesh.
  int right_angles = 0;
  for (double a : prepared->measures.face_angle) {
    right_angles += std::fabs(a - M_PI / 2) < 1e-9;
  }
  EXPECT_EQ(right_angles, 12 * 3);
}

TEST(PrepareMeshTest, MovesWithoutCopyingTheMesh) {
  const Fixture cube = Cube(2);
  absl::StatusOr<PreparedMesh> prepared = PrepareMesh(cube.mesh);
  ASSERT_TRUE(prepared.ok());
  const IntakeMesh* intake = prepared->intake.get();
  const PreparedMesh moved = *std::move(prepared);
  EXPECT_EQ(moved.intake.get(), intake);
}

TEST(PrepareMeshTest, ReportsProgressAsTheFirstStagesOfADetection) {
  std::vector<std::string> stages;
  RunControl control;
  control.progress = [&](std::string_view stage, double) {
    stages.emplace_back(stage);
  };
  ASSERT_TRUE(PrepareMesh(Cube(2).mesh, control).ok());
  EXPECT_THAT(stages, ElementsAre("intake", "measures"));
}

TEST(PrepareMeshTest, BadMeshAndStopAreErrors) {
  MeshArrays nan = Cube(2).mesh;
  nan.positions[3][1] = NAN;
  absl::StatusOr<PreparedMesh> bad = PrepareMesh(nan);
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(bad.status().message(), HasSubstr("vertex 3"));
  EXPECT_EQ(PrepareMesh(MeshArrays{}).status().code(),
            absl::StatusCode::kInvalidArgument);
  StopToken stop;
  stop.RequestStop();
  RunControl control;
  control.stop = &stop;
  EXPECT_EQ(PrepareMesh(Cube(2).mesh, control).status().code(),
            absl::StatusCode::kCancelled);
}

// One prepared mesh, detected twice with other options: each result is the
// one the arrays give, and the prepared measures are left as they were.
TEST(PrepareMeshTest, DetectionOnAPreparedMeshIsDetectionOnItsArrays) {
  const Fixture noisy = WithNormalNoise(ChamferedBox(45, 8), 0.05, 7);
  absl::StatusOr<PreparedMesh> prepared = PrepareMesh(noisy.mesh);
  ASSERT_TRUE(prepared.ok());
  const std::vector<double> face_angle = prepared->measures.face_angle;
  for (const DetectOptions& options :
       {DetectOptions{}, DetectOptions::Paper()}) {
    std::vector<std::string> progress;
    RunControl control;
    control.progress = [&](std::string_view stage, double) {
      progress.emplace_back(stage);
    };
    absl::StatusOr<DetectionResult> on_prepared =
        DetectFeatures(*prepared, options, control);
    absl::StatusOr<DetectionResult> on_arrays =
        DetectFeatures(noisy.mesh, options);
    ASSERT_TRUE(on_prepared.ok()) << on_prepared.status();
    ASSERT_TRUE(on_arrays.ok()) << on_arrays.status();
    EXPECT_FALSE(on_arrays->edges.empty());
    ExpectSameDetection(*on_prepared, *on_arrays);
    ASSERT_FALSE(progress.empty());
    EXPECT_NE(progress.front(), "intake");
    EXPECT_NE(progress.front(), "measures");
    EXPECT_EQ(prepared->measures.face_angle, face_angle);
  }
}

TEST(PrepareMeshTest, MatchingPreparedMeshesIsMatchingTheirArrays) {
  const Fixture fa = Cube(4);
  const Fixture fb = WithNormalNoise(Cube(9), 0.05, 7);
  absl::StatusOr<PreparedMesh> a = PrepareMesh(fa.mesh);
  absl::StatusOr<PreparedMesh> b = PrepareMesh(fb.mesh);
  ASSERT_TRUE(a.ok() && b.ok());
  absl::StatusOr<DetectionResult> da = DetectFeatures(*a, {});
  absl::StatusOr<DetectionResult> db = DetectFeatures(*b, {});
  ASSERT_TRUE(da.ok() && db.ok());
  absl::StatusOr<MatchResult> on_prepared = MatchFeatures(*a, *da, *b, *db, {});
  absl::StatusOr<MatchResult> on_arrays =
      MatchFeatures(fa.mesh, *da, fb.mesh, *db, {});
  ASSERT_TRUE(on_prepared.ok()) << on_prepared.status();
  ASSERT_TRUE(on_arrays.ok()) << on_arrays.status();
  EXPECT_EQ(on_prepared->corners.size(), 8u);
  ASSERT_EQ(on_prepared->corners.size(), on_arrays->corners.size());
  for (size_t i = 0; i < on_arrays->corners.size(); ++i) {
    EXPECT_EQ(on_prepared->corners[i].vertex_a, on_arrays->corners[i].vertex_a);
    EXPECT_EQ(on_prepared->corners[i].vertex_b, on_arrays->corners[i].vertex_b);
  }
  ASSERT_EQ(on_prepared->curves.size(), on_arrays->curves.size());
  for (size_t i = 0; i < on_arrays->curves.size(); ++i) {
    EXPECT_EQ(on_prepared->curves[i].curve_b, on_arrays->curves[i].curve_b);
    EXPECT_EQ(on_prepared->curves[i].distance, on_arrays->curves[i].distance);
  }
  EXPECT_EQ(on_prepared->stats.curve_rounds, on_arrays->stats.curve_rounds);
  EXPECT_EQ(StageNames(on_prepared->timings), StageNames(on_arrays->timings));
  // A detection of another mesh is refused as before.
  EXPECT_EQ(MatchFeatures(*a, *db, *b, *db, {}).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(NameMeshTest, PrefixesMeshErrorsOnly) {
  EXPECT_EQ(NameMesh("a", absl::InvalidArgumentError("face 5 is bad")),
            absl::InvalidArgumentError("mesh a: face 5 is bad"));
  EXPECT_EQ(NameMesh("b", absl::CancelledError("stop")),
            absl::CancelledError("stop"));
  EXPECT_EQ(NameMesh("b", absl::DeadlineExceededError("late")),
            absl::DeadlineExceededError("late"));
  EXPECT_TRUE(NameMesh("a", absl::OkStatus()).ok());
}

}  // namespace
}  // namespace ridgeline
