#include "core/detect.h"

#include <cmath>
#include <set>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/core/test_meshes.h"

namespace ridgeline {
namespace {

using ::ridgeline::testing::Cone;
using ::ridgeline::testing::Cube;
using ::ridgeline::testing::HeightField;
using ::ridgeline::testing::Prism;
using ::ridgeline::testing::RegularPolygon;
using ::ridgeline::testing::Sphere;
using ::testing::HasSubstr;

TEST(DetectFeaturesTest, CubeHasTwelveRidgesAndEightJunctions) {
  for (int n : {1, 4}) {
    const auto r = DetectFeatures(Cube(n), DetectOptions{});
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->edges.size(), static_cast<size_t>(12 * n));
    for (const FeatureEdge& e : r->edges) {
      EXPECT_NEAR(e.face_angle_deg, 90, 1e-9);
      EXPECT_LT(e.v0, e.v1);
    }
    ASSERT_EQ(r->corners.size(), 8u);
    for (const Corner& c : r->corners) {
      EXPECT_EQ(c.rank, 3);
      EXPECT_EQ(c.kind, CornerKind::kJunction);
    }
    ASSERT_EQ(r->curves.size(), 12u);
    for (const FeatureCurve& c : r->curves) {
      EXPECT_FALSE(c.closed);
      ASSERT_TRUE(c.front_corner.has_value() && c.back_corner.has_value());
      EXPECT_EQ(r->corners[*c.front_corner].vertex, c.vertices.front());
      EXPECT_EQ(r->corners[*c.back_corner].vertex, c.vertices.back());
    }
    EXPECT_EQ(r->stats.dropped_short + r->stats.dropped_long, 0);
  }
}

TEST(DetectFeaturesTest, SmoothSphereHasNothing) {
  for (auto [rings, segments] : {std::pair{8, 16}, std::pair{24, 48}}) {
    const auto r = DetectFeatures(Sphere(rings, segments), DetectOptions{});
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_TRUE(r->edges.empty()) << rings;
    EXPECT_TRUE(r->corners.empty()) << rings;
    EXPECT_TRUE(r->curves.empty()) << rings;
  }
}

TEST(DetectFeaturesTest, ConeHasATipAndARimLoop) {
  const auto r = DetectFeatures(Cone(48, std::sqrt(3.0)), DetectOptions{});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->edges.size(), 48u);
  ASSERT_EQ(r->corners.size(), 1u);
  EXPECT_EQ(r->corners[0].vertex, 0u);
  EXPECT_EQ(r->corners[0].kind, CornerKind::kTip);
  ASSERT_EQ(r->curves.size(), 1u);
  EXPECT_TRUE(r->curves[0].closed);
}

// The paper's Figure 2: z = y^2 + |x| max(0, y)^2 is not differentiable
// along x = 0, y > 0, but is at the origin: the crease fades out there.
TEST(DetectFeaturesTest, PapersHeightFieldGivesAnOpenEndedCurve) {
  const int n = 40;
  MeshArrays mesh = HeightField(
      [](double x, double y) {
        const double p = std::max(0.0, y);
        return y * y + std::fabs(x) * p * p;
      },
      n, -1, 1, -1, 1);
  const auto r = DetectFeatures(mesh, DetectOptions{});
  ASSERT_TRUE(r.ok()) << r.status();
  // The crease's vertices are at x = 0, i.e. grid column n / 2.
  std::set<uint32_t> crease;
  for (const FeatureEdge& e : r->edges) {
    const auto& p = mesh.positions[e.v0];
    const auto& q = mesh.positions[e.v1];
    if (p[0] == 0 && q[0] == 0) crease.insert({e.v0, e.v1});
  }
  EXPECT_GE(crease.size(), 5u);
  int open_ends_on_crease = 0;
  for (const Corner& c : r->corners) {
    if (c.kind == CornerKind::kOpenEnd && mesh.positions[c.vertex][0] == 0 &&
        mesh.positions[c.vertex][1] > -1 && mesh.positions[c.vertex][1] < 1) {
      ++open_ends_on_crease;
      EXPECT_EQ(c.rank, -1);
    }
  }
  EXPECT_EQ(open_ends_on_crease, 1);
}

TEST(DetectFeaturesTest, SameInputSameOutput) {
  const MeshArrays mesh = Cube(6);
  const auto a = DetectFeatures(mesh, DetectOptions{});
  const auto b = DetectFeatures(mesh, DetectOptions{});
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->edges.size(), b->edges.size());
  for (size_t i = 0; i < a->edges.size(); ++i) {
    EXPECT_EQ(a->edges[i].v0, b->edges[i].v0);
    EXPECT_EQ(a->edges[i].v1, b->edges[i].v1);
    EXPECT_EQ(a->edges[i].face_angle_deg, b->edges[i].face_angle_deg);
  }
  ASSERT_EQ(a->curves.size(), b->curves.size());
  for (size_t i = 0; i < a->curves.size(); ++i) {
    EXPECT_EQ(a->curves[i].vertices, b->curves[i].vertices);
  }
}

TEST(DetectFeaturesTest, ScaleAndRigidMotionChangeNothing) {
  const MeshArrays mesh = Cube(5);
  const auto base = DetectFeatures(mesh, DetectOptions{});
  ASSERT_TRUE(base.ok());
  for (double scale : {1e-3, 1e3}) {
    MeshArrays moved = mesh;
    const double c = std::cos(0.7), s = std::sin(0.7);
    for (auto& p : moved.positions) {
      const double x = p[0], y = p[1];
      p = {scale * (c * x - s * y) + 3, scale * (s * x + c * y) - 2,
           scale * p[2] + 1};
    }
    const auto r = DetectFeatures(moved, DetectOptions{});
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r->edges.size(), base->edges.size()) << scale;
    for (size_t i = 0; i < r->edges.size(); ++i) {
      EXPECT_EQ(r->edges[i].v0, base->edges[i].v0);
      EXPECT_EQ(r->edges[i].v1, base->edges[i].v1);
    }
    EXPECT_EQ(r->corners.size(), base->corners.size());
    EXPECT_EQ(r->curves.size(), base->curves.size());
  }
}

TEST(DetectFeaturesTest, ReportsStagesProgressAndStats) {
  std::vector<std::string> stages;
  double last = -1;
  bool monotone = true;
  RunControl control;
  control.progress = [&](std::string_view stage, double fraction) {
    stages.emplace_back(stage);
    monotone = monotone && fraction >= last;
    last = fraction;
  };
  const auto r = DetectFeatures(Cube(3), DetectOptions{}, control);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(monotone);
  EXPECT_EQ(last, 1.0);
  EXPECT_GE(r->timings.size(), 4u);
  EXPECT_EQ(r->stats.strong_edges, 36);
  EXPECT_GT(r->stats.seeds, 0);
  EXPECT_GE(r->stats.subcurves, 12);
  EXPECT_EQ(r->vertices, 56);
  EXPECT_EQ(r->faces, 108);
  EXPECT_EQ(r->options, DetectOptions{});
}

// Paper() is the paper's algorithm: none of Ridgeline's detection stages
// runs, and the defaults run all of them, in docs/DETECTOR.md's order
// (patches describes the result afterwards).
TEST(DetectFeaturesTest, PaperRunsOnlyThePapersStages) {
  auto stage_names = [](const DetectionResult& r) {
    std::vector<std::string> names;
    for (const StageTiming& t : r.timings) names.emplace_back(t.stage);
    return names;
  };
  const auto paper = DetectFeatures(Cube(3), DetectOptions::Paper());
  ASSERT_TRUE(paper.ok());
  EXPECT_EQ(stage_names(*paper),
            (std::vector<std::string>{"intake", "measures", "curves",
                                      "topology", "output", "patches"}));
  const auto defaults = DetectFeatures(Cube(3), DetectOptions{});
  ASSERT_TRUE(defaults.ok());
  EXPECT_EQ(stage_names(*defaults),
            (std::vector<std::string>{"intake", "measures", "local_noise",
                                      "edge_contrast", "curves", "second_look",
                                      "topology", "output", "patches"}));
}

TEST(DetectFeaturesTest, StopTokenCancelsAndDeadlineExpires) {
  StopToken stop;
  stop.RequestStop();
  RunControl control;
  control.stop = &stop;
  EXPECT_EQ(DetectFeatures(Cube(2), DetectOptions{}, control).status().code(),
            absl::StatusCode::kCancelled);
  StopToken late(absl::Now() - absl::Seconds(1));
  control.stop = &late;
  EXPECT_EQ(DetectFeatures(Cube(2), DetectOptions{}, control).status().code(),
            absl::StatusCode::kDeadlineExceeded);
}

TEST(DetectFeaturesTest, BadOptionsAndBadMeshesAreInvalidArgument) {
  DetectOptions bad;
  bad.face_angle_ratio = 0.5;
  auto r = DetectFeatures(Cube(1), bad);
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("face_angle_ratio"));
  MeshArrays nan = Cube(1);
  nan.positions[3][1] = std::nan("");
  EXPECT_EQ(DetectFeatures(nan, DetectOptions{}).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(DetectFeatures(MeshArrays{}, DetectOptions{}).status().code(),
            absl::StatusCode::kInvalidArgument);
}

// The paper's hard case: a 6-facet cylinder one strip tall, whose facets
// meet at 60 degrees, above the paper's theta_u. Ridgeline's default rules
// see a smooth surface with its two rim loops. The paper's preset loses a
// rim instead: every vertex of the second rim is next to the first, so it
// is long-false (the thin-wall case), and only 6 of the 12 rim edges stay.
TEST(DetectFeaturesTest, CoarseCylinderFacetsAreNotRidgesByDefault) {
  const MeshArrays cylinder = Prism(RegularPolygon(6), 2.0);
  const auto ours = DetectFeatures(cylinder, DetectOptions{});
  ASSERT_TRUE(ours.ok());
  EXPECT_EQ(ours->edges.size(), 12u);
  ASSERT_EQ(ours->curves.size(), 2u);
  EXPECT_TRUE(ours->curves[0].closed && ours->curves[1].closed);
  EXPECT_TRUE(ours->corners.empty());
  const auto paper = DetectFeatures(cylinder, DetectOptions::Paper());
  ASSERT_TRUE(paper.ok());
  EXPECT_EQ(paper->edges.size(), 6u);
}

TEST(CornerKindNameTest, WireNames) {
  EXPECT_STREQ(CornerKindName(CornerKind::kTip), "tip");
  EXPECT_STREQ(CornerKindName(CornerKind::kTerminus), "terminus");
  EXPECT_STREQ(CornerKindName(CornerKind::kTurn), "turn");
  EXPECT_STREQ(CornerKindName(CornerKind::kJunction), "junction");
  EXPECT_STREQ(CornerKindName(CornerKind::kOpenEnd), "open_end");
}

}  // namespace
}  // namespace ridgeline
