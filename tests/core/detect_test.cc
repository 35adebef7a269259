#include "core/detect.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/detection_expectations.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

TEST(DetectFeaturesTest, CubeHasTwelveRidgesAndEightJunctions) {
  for (int n : {1, 4}) {
    const auto r = DetectFeatures(CubeMesh(n), DetectOptions{});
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
    const auto r = DetectFeatures(SphereMesh(rings, segments), DetectOptions{});
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_TRUE(r->edges.empty()) << rings;
    EXPECT_TRUE(r->corners.empty()) << rings;
    EXPECT_TRUE(r->curves.empty()) << rings;
  }
}

TEST(DetectFeaturesTest, ConeHasATipAndARimLoop) {
  const auto r = DetectFeatures(ConeMesh(48, std::sqrt(3.0)), DetectOptions{});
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
  MeshArrays mesh = HeightFieldMesh(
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
  const MeshArrays mesh = CubeMesh(6);
  const auto a = DetectFeatures(mesh, DetectOptions{});
  const auto b = DetectFeatures(mesh, DetectOptions{});
  ASSERT_TRUE(a.ok() && b.ok());
  ExpectSameDetection(*a, *b);
}

TEST(DetectFeaturesTest, ScaleAndRigidMotionChangeNothing) {
  const MeshArrays mesh = CubeMesh(5);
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
  const auto r = DetectFeatures(CubeMesh(3), DetectOptions{}, control);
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

std::vector<std::string> StageNames(const DetectionResult& r) {
  std::vector<std::string> names;
  for (const StageTiming& t : r.timings) names.emplace_back(t.stage);
  return names;
}

std::vector<std::string> Without(std::vector<std::string> names,
                                 const std::vector<std::string>& skipped) {
  for (const std::string& s : skipped) {
    names.erase(std::remove(names.begin(), names.end(), s), names.end());
  }
  return names;
}

// CubeMesh(n) with every vertex moved by 5% of its edge length in a fixed
// pseudo-random direction: noisy everywhere.
MeshArrays NoisyCube(int n) {
  MeshArrays m = CubeMesh(n);
  uint32_t state = 12345;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / (1u << 24) - 0.5;
  };
  for (auto& p : m.positions) {
    for (double& c : p) c += 0.1 * next() / n;
  }
  return m;
}

// A cone over a 96-pointed star: its apex is a hub (valence 96 >= 64) where
// ridges and valleys arrive.
MeshArrays StarCone() {
  MeshArrays m = ConeMesh(96, 1.0);
  for (size_t i = 1; i <= 96; i += 2) {
    m.positions[i][0] *= 0.3;
    m.positions[i][1] *= 0.3;
  }
  return m;
}

std::vector<MeshArrays> RuleMeshes() {
  return {CubeMesh(3),
          NoisyCube(8),
          PrismMesh(RegularPolygon(6), 2.0),
          PrismMesh(RegularPolygon(12), 2.0),
          StarCone(),
          HeightFieldMesh(
              [](double x, double y) {
                const double p = std::max(0.0, y);
                return y * y + std::fabs(x) * p * p;
              },
              20, -1, 1, -1, 1)};
}

// Paper() is the paper's algorithm: none of Ridgeline's detection stages
// runs, and the defaults run all of them, in docs/DETECTOR.md's order
// (patches describes the result afterwards). The master switch and the
// rules one by one agree: adaptive_rules with every rule off is Paper().
TEST(DetectFeaturesTest, PaperRunsOnlyThePapersStages) {
  const std::vector<std::string> papers = {"intake",   "measures", "curves",
                                           "topology", "output",   "patches"};
  const std::vector<std::string> ours = {"intake",         "measures",
                                         "local_noise",    "line_average",
                                         "edge_contrast",  "curves",
                                         "second_look",    "crease_gaps",
                                         "corner_bridges", "corner_connectors",
                                         "topology",       "output",
                                         "patches"};
  DetectOptions all_off;
  all_off.edge_angle_lower_deg = DetectOptions::Paper().edge_angle_lower_deg;
  all_off.rules = DetectOptions::RulesOff();
  ASSERT_TRUE(all_off.adaptive_rules);
  for (const MeshArrays& mesh : RuleMeshes()) {
    const auto paper = DetectFeatures(mesh, DetectOptions::Paper());
    ASSERT_TRUE(paper.ok());
    EXPECT_EQ(StageNames(*paper), papers);
    const auto off = DetectFeatures(mesh, all_off);
    ASSERT_TRUE(off.ok());
    EXPECT_EQ(StageNames(*off), papers);
    ExpectSameDetection(*paper, *off);
    const auto defaults = DetectFeatures(mesh, DetectOptions{});
    ASSERT_TRUE(defaults.ok());
    // Line averaging runs only where noise was found.
    EXPECT_EQ(StageNames(*defaults), defaults->stats.line_averaged_edges > 0
                                         ? ours
                                         : Without(ours, {"line_average"}));
  }
  const auto noisy = DetectFeatures(NoisyCube(8), DetectOptions{});
  ASSERT_TRUE(noisy.ok());
  EXPECT_GT(noisy->stats.line_averaged_edges, 0);
}

// A rule with a stage of its own, turned off, is that stage skipped; the
// others still run.
TEST(DetectFeaturesTest, EachRuleOffSkipsItsStage) {
  using Rules = DetectOptions::Rules;
  const std::vector<
      std::pair<std::vector<bool Rules::*>, std::vector<std::string>>>
      cases = {
          {{&Rules::local_noise}, {"local_noise", "line_average"}},
          {{&Rules::line_averaging}, {"line_average"}},
          {{&Rules::smooth_turning, &Rules::crisp_seeds}, {"edge_contrast"}},
          {{&Rules::second_look}, {"second_look"}},
          {{&Rules::crease_gaps}, {"crease_gaps"}},
          {{&Rules::corner_bridges}, {"corner_bridges"}},
          {{&Rules::corner_connectors}, {"corner_connectors"}},
      };
  const MeshArrays mesh = NoisyCube(8);
  const auto defaults = DetectFeatures(mesh, DetectOptions{});
  ASSERT_TRUE(defaults.ok());
  for (const auto& [fields, skipped] : cases) {
    DetectOptions options;
    for (bool Rules::*field : fields) options.rules.*field = false;
    const auto r = DetectFeatures(mesh, options);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(StageNames(*r), Without(StageNames(*defaults), skipped))
        << skipped.front();
  }
}

// These rules are live on small meshes: turning one alone off changes the
// features (every rule, on the accuracy suite: rules_test).
TEST(DetectFeaturesTest, EachRuleOffChangesSomething) {
  using Rules = DetectOptions::Rules;
  const std::vector<MeshArrays> meshes = RuleMeshes();
  std::vector<DetectionResult> defaults;
  for (const MeshArrays& mesh : meshes) {
    defaults.push_back(*DetectFeatures(mesh, DetectOptions{}));
  }
  auto differs = [](const DetectionResult& a, const DetectionResult& b) {
    return a.edges.size() != b.edges.size() ||
           a.corners.size() != b.corners.size() ||
           a.curves.size() != b.curves.size() ||
           a.stats.dropped_short != b.stats.dropped_short ||
           a.stats.line_averaged_edges != b.stats.line_averaged_edges;
  };
  for (bool Rules::*field :
       {&Rules::local_noise, &Rules::line_averaging, &Rules::smooth_turning}) {
    DetectOptions options;
    options.rules.*field = false;
    bool changed = false;
    for (size_t i = 0; i < meshes.size(); ++i) {
      const auto r = DetectFeatures(meshes[i], options);
      ASSERT_TRUE(r.ok());
      changed = changed || differs(*r, defaults[i]);
    }
    EXPECT_TRUE(changed) << "rule "
                         << (&(options.rules.*field) -
                             &options.rules.local_noise);
  }
}

// The hub index is speed only: the same features with and without it, on a
// mesh whose curves arrive at a hub, with the paper's rules and ours.
TEST(DetectFeaturesTest, HubIndexChangesNoResult) {
  for (DetectOptions options : {DetectOptions{}, DetectOptions::Paper()}) {
    const auto with = DetectFeatures(StarCone(), options);
    options.hub_index = false;
    const auto without = DetectFeatures(StarCone(), options);
    ASSERT_TRUE(with.ok() && without.ok());
    EXPECT_FALSE(with->edges.empty());
    ExpectSameDetection(*with, *without);
  }
}

TEST(DetectFeaturesTest, StopTokenCancelsAndDeadlineExpires) {
  StopToken stop;
  stop.RequestStop();
  RunControl control;
  control.stop = &stop;
  EXPECT_EQ(
      DetectFeatures(CubeMesh(2), DetectOptions{}, control).status().code(),
      absl::StatusCode::kCancelled);
  StopToken late(absl::Now() - absl::Seconds(1));
  control.stop = &late;
  EXPECT_EQ(
      DetectFeatures(CubeMesh(2), DetectOptions{}, control).status().code(),
      absl::StatusCode::kDeadlineExceeded);
}

TEST(DetectFeaturesTest, BadOptionsAndBadMeshesAreInvalidArgument) {
  DetectOptions bad;
  bad.face_angle_ratio = 0.5;
  auto r = DetectFeatures(CubeMesh(1), bad);
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(r.status().message(), HasSubstr("face_angle_ratio"));
  MeshArrays nan = CubeMesh(1);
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
  const MeshArrays cylinder = PrismMesh(RegularPolygon(6), 2.0);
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
