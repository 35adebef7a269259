// MatchFeatures on meshes built in code with exact truth: one shape at two
// resolutions, two tessellations, noise, an open-ended crease, a missing
// chamfer, turns only one mesh has, determinism and errors. Real meshes:
// feature_matching_real_test.cc.
#include "core/feature_matching.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/detect.h"
#include "core/vec3.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/matching_fixtures.h"

namespace ridgeline {
namespace {

using Point = FixturePoint;

DetectionResult Detect(const Fixture& f) {
  auto r = DetectFeatures(f.mesh, DetectOptions{});
  EXPECT_TRUE(r.ok()) << f.name << ": " << r.status();
  return *r;
}

std::set<VertexPair> DetectedEdges(const DetectionResult& d) {
  std::set<VertexPair> out;
  for (const FeatureEdge& e : d.edges) out.insert(MakePair(e.v0, e.v1));
  return out;
}

std::vector<VertexPair> ChainEdges(const FeatureCurve& c) {
  std::vector<VertexPair> out;
  for (size_t i = 0; i + 1 < c.vertices.size(); ++i) {
    out.push_back(MakePair(c.vertices[i], c.vertices[i + 1]));
  }
  if (c.closed && c.vertices.size() > 2) {
    out.push_back(MakePair(c.vertices.back(), c.vertices.front()));
  }
  return out;
}

double LongestTruthEdge(const Fixture& f) {
  double h = 0;
  for (const VertexPair& e : f.truth.edges) {
    h = std::max(
        h, Distance(f.mesh.positions[e.first], f.mesh.positions[e.second]));
  }
  return h;
}

// Every true feature of both fixtures matched, nothing false matched, and
// every correspondence within the coarser mesh's edge length.
// `corner_distance`: how far matched true corners may be apart (0 unless a
// fixture is noisy).
void ExpectPerfectMatch(const Fixture& fa, const Fixture& fb,
                        double corner_distance = 1e-9) {
  SCOPED_TRACE(fa.name + " vs " + fb.name);
  const DetectionResult da = Detect(fa), db = Detect(fb);
  // The matcher cannot be better than the detector: check that first.
  ASSERT_EQ(DetectedEdges(da), fa.truth.edges);
  ASSERT_EQ(DetectedEdges(db), fb.truth.edges);
  auto r = MatchFeatures(fa.mesh, da, fb.mesh, db, MatchOptions{});
  ASSERT_TRUE(r.ok()) << r.status();
  const MatchResult& m = *r;

  EXPECT_THAT(m.a.unmatched_corners, ::testing::IsEmpty());
  EXPECT_THAT(m.b.unmatched_corners, ::testing::IsEmpty());
  EXPECT_THAT(m.a.unmatched_curves, ::testing::IsEmpty());
  EXPECT_THAT(m.b.unmatched_curves, ::testing::IsEmpty());
  EXPECT_EQ(m.a.removed_edges, 0);
  EXPECT_EQ(m.b.removed_edges, 0);

  // Corners: each true corner of a with the true corner of b at its place.
  ASSERT_EQ(m.corners.size(), m.a.corners.size());
  ASSERT_EQ(m.corners.size(), m.b.corners.size());
  size_t true_corners = 0;
  for (const MatchedCorner& c : m.corners) {
    const bool ta = fa.truth.corners.count(c.vertex_a) > 0;
    const bool tb = fb.truth.corners.count(c.vertex_b) > 0;
    EXPECT_EQ(ta, tb) << c.vertex_a << " ~ " << c.vertex_b;
    true_corners += ta;
    EXPECT_LE(
        Distance(fa.mesh.positions[c.vertex_a], fb.mesh.positions[c.vertex_b]),
        corner_distance);
  }
  EXPECT_EQ(true_corners, fa.truth.corners.size());
  EXPECT_EQ(fa.truth.corners.size(), fb.truth.corners.size());

  // Curves: all matched one to one, each made of true edges only.
  ASSERT_EQ(m.curves.size(), m.a.curves.size());
  ASSERT_EQ(m.curves.size(), m.b.curves.size());
  const double h = std::max(LongestTruthEdge(fa), LongestTruthEdge(fb));
  for (const MatchedCurve& c : m.curves) {
    const FeatureCurve& ca = m.a.curves[c.curve_a];
    const FeatureCurve& cb = m.b.curves[c.curve_b];
    for (const VertexPair& e : ChainEdges(ca))
      EXPECT_TRUE(fa.truth.edges.count(e));
    for (const VertexPair& e : ChainEdges(cb))
      EXPECT_TRUE(fb.truth.edges.count(e));
    EXPECT_EQ(ca.closed, cb.closed);
    EXPECT_NEAR(c.length_a, c.length_b, h);
    ASSERT_EQ(c.a_on_b.size(), ca.vertices.size());
    ASSERT_EQ(c.b_on_a.size(), cb.vertices.size());
    for (size_t i = 0; i < ca.vertices.size(); ++i) {
      const CurvePoint& p = c.a_on_b[i];
      EXPECT_EQ(p.vertex, ca.vertices[i]);
      EXPECT_TRUE(fb.truth.edges.count(MakePair(p.edge_from, p.edge_to)));
      EXPECT_GE(p.t, 0);
      EXPECT_LE(p.t, 1);
      EXPECT_LE(p.distance, h) << "vertex " << p.vertex;
    }
    for (size_t j = 0; j < cb.vertices.size(); ++j) {
      const CurvePoint& p = c.b_on_a[j];
      EXPECT_EQ(p.vertex, cb.vertices[j]);
      EXPECT_TRUE(fa.truth.edges.count(MakePair(p.edge_from, p.edge_to)));
      EXPECT_LE(p.distance, h) << "vertex " << p.vertex;
    }
  }
}

// (The shallow-chamfer boxes of the fixtures are left out while the
// detector misses their 10-25 degree bevels: matching cannot recover what
// detection lost, and the precondition check would fail.)
TEST(FeatureMatchingTest, OneShapeAtTwoResolutionsMatchesCompletely) {
  ExpectPerfectMatch(Cube(4), Cube(9));
  ExpectPerfectMatch(PlateWithHole(32), PlateWithHole(64));
  ExpectPerfectMatch(BoxWithCylinder(32), BoxWithCylinder(64));
  ExpectPerfectMatch(ChamferCube(true, 0.5, 6), ChamferCube(true, 0.5, 13));
}

TEST(FeatureMatchingTest, TwoTessellationsMatchCompletely) {
  ExpectPerfectMatch(FlipDiagonals(BoxWithCylinder(32)), BoxWithCylinder(32));
  ExpectPerfectMatch(PlateWithHole(32), FlipDiagonals(PlateWithHole(64)));
  ExpectPerfectMatch(FlipDiagonals(Cube(9)), Cube(4));
}

// Vertices moved along the normal by 5% of the local edge length: true
// corners are still paired (within that noise), curves too.
TEST(FeatureMatchingTest, NoisyMeshMatchesTheCleanOne) {
  // 5% of the mean incident edge, diagonals included: <= sqrt(2) x side.
  ExpectPerfectMatch(WithNormalNoise(Cube(9), 0.05, 7), Cube(4),
                     0.05 * std::sqrt(2.0) * 2.0 / 9);
  ExpectPerfectMatch(WithNormalNoise(PlateWithHole(64), 0.05, 11),
                     PlateWithHole(32), 0.05);
}

// The paper's height field at two resolutions (40 and 80: at 20 the
// detector misses the crease): its crease fades out at an
// open end whose place depends on the mesh. Everything matches but the open
// ends (kept: the crease still ends there), and the crease's
// correspondence runs monotonically along its partner, the part beyond the
// partner's end clamped to that end.
TEST(FeatureMatchingTest, OpenEndedCreaseMatchesWithClampedCorrespondence) {
  const Fixture fa = HeightField(40), fb = HeightField(80);
  const DetectionResult da = Detect(fa), db = Detect(fb);
  auto r = MatchFeatures(fa.mesh, da, fb.mesh, db, MatchOptions{});
  ASSERT_TRUE(r.ok()) << r.status();
  const MatchResult& m = *r;
  EXPECT_THAT(m.a.unmatched_curves, ::testing::IsEmpty());
  EXPECT_THAT(m.b.unmatched_curves, ::testing::IsEmpty());
  EXPECT_EQ(m.curves.size(), da.curves.size());
  EXPECT_EQ(m.curves.size(), db.curves.size());
  for (const MatchSide* side : {&m.a, &m.b}) {
    EXPECT_LE(side->unmatched_corners.size(), 1u);
    for (const UnmatchedCorner& c : side->unmatched_corners) {
      EXPECT_EQ(c.kind, CornerKind::kOpenEnd);
      EXPECT_FALSE(c.removed);
    }
  }
  // The crease is the curve with an open end.
  int creases = 0;
  for (const MatchedCurve& c : m.curves) {
    const FeatureCurve& ca = m.a.curves[c.curve_a];
    bool open_end = false;
    for (auto corner : {ca.front_corner, ca.back_corner}) {
      open_end |= corner && m.a.corners[*corner].kind == CornerKind::kOpenEnd;
    }
    if (!open_end) continue;
    ++creases;
    // Arc-length position of each image along b's chain: never decreasing
    // (or never increasing when b runs the other way).
    const FeatureCurve& cb = m.b.curves[c.curve_b];
    std::map<uint32_t, size_t> at;
    for (size_t i = 0; i < cb.vertices.size(); ++i) at[cb.vertices[i]] = i;
    std::vector<double> pos;
    for (const CurvePoint& p : c.a_on_b) {
      ASSERT_TRUE(at.count(p.edge_from) && at.count(p.edge_to));
      pos.push_back(at[p.edge_from] +
                    p.t *
                        (static_cast<double>(at[p.edge_to]) - at[p.edge_from]));
    }
    if (c.reversed) std::reverse(pos.begin(), pos.end());
    EXPECT_TRUE(std::is_sorted(pos.begin(), pos.end()));
  }
  EXPECT_EQ(creases, 1);
}

TEST(FeatureMatchingTest, FlippingChangesTheTessellation) {
  const Fixture f = BoxWithCylinder(32);
  const Fixture g = FlipDiagonals(f);
  std::set<std::array<uint32_t, 3>> tf, tg;
  auto sorted = [](std::array<uint32_t, 3> t) {
    std::sort(t.begin(), t.end());
    return t;
  };
  for (const auto& t : f.mesh.triangles) tf.insert(sorted(t));
  for (const auto& t : g.mesh.triangles) tg.insert(sorted(t));
  std::vector<std::array<uint32_t, 3>> common;
  std::set_intersection(tf.begin(), tf.end(), tg.begin(), tg.end(),
                        std::back_inserter(common));
  EXPECT_LT(common.size(), tf.size() / 4);
}

// The chamfer of one cube edge against the plain cube: exactly the
// chamfer's features come back unmatched on one side, and the plain edge
// with its two corners on the other.
TEST(FeatureMatchingTest, MissingChamferComesBackUnmatched) {
  constexpr double kLeg = 0.5;
  for (int n : {6, 9}) {
    const Fixture fa = ChamferCube(true, kLeg, n);
    const Fixture fb = ChamferCube(false, kLeg, n + 2);
    SCOPED_TRACE(n);
    const DetectionResult da = Detect(fa), db = Detect(fb);
    ASSERT_EQ(DetectedEdges(da), fa.truth.edges);
    ASSERT_EQ(DetectedEdges(db), fb.truth.edges);
    ASSERT_EQ(da.curves.size(), 15u);
    ASSERT_EQ(db.curves.size(), 12u);
    auto r = MatchFeatures(fa.mesh, da, fb.mesh, db, MatchOptions{});
    ASSERT_TRUE(r.ok()) << r.status();
    const MatchResult& m = *r;

    // On the chamfer's plane y - z = leg - 2 (its two long edges and the
    // two short ones at its ends).
    auto on_chamfer = [&](const Point& p) {
      return std::fabs(p[1] - p[2] - (kLeg - 2)) < 1e-9;
    };
    ASSERT_EQ(m.a.unmatched_curves.size(), 4u);
    for (const UnmatchedCurve& u : m.a.unmatched_curves) {
      EXPECT_TRUE(u.removed);
      EXPECT_EQ(u.reason, UnmatchedReason::kNoCurveWithinTolerance);
      for (uint32_t v : u.curve.vertices) {
        EXPECT_TRUE(on_chamfer(fa.mesh.positions[v])) << v;
      }
    }
    ASSERT_EQ(m.a.unmatched_corners.size(), 4u);
    for (const UnmatchedCorner& c : m.a.unmatched_corners) {
      EXPECT_TRUE(on_chamfer(fa.mesh.positions[c.vertex]));
      EXPECT_FALSE(c.removed);  // The shortened cube edges still end there.
    }
    // b: the plain edge y = -1, z = 1 and its two end corners.
    auto on_edge = [&](const Point& p) {
      return std::fabs(p[1] + 1) < 1e-9 && std::fabs(p[2] - 1) < 1e-9;
    };
    ASSERT_EQ(m.b.unmatched_curves.size(), 1u);
    EXPECT_TRUE(m.b.unmatched_curves[0].removed);
    for (uint32_t v : m.b.unmatched_curves[0].curve.vertices) {
      EXPECT_TRUE(on_edge(fb.mesh.positions[v]));
    }
    ASSERT_EQ(m.b.unmatched_corners.size(), 2u);
    for (const UnmatchedCorner& c : m.b.unmatched_corners) {
      EXPECT_TRUE(on_edge(fb.mesh.positions[c.vertex]));
      EXPECT_EQ(c.rank, 2);  // Was a junction; its third curve is gone.
    }
    // Everything else pairs up: the 6 untouched corners, the 11 edges.
    EXPECT_EQ(m.corners.size(), 6u);
    EXPECT_EQ(m.curves.size(), 11u);
    EXPECT_EQ(m.a.curves.size(), 11u);
    EXPECT_EQ(m.b.curves.size(), 11u);
    for (const MatchedCorner& c : m.corners) EXPECT_EQ(c.distance, 0);
  }
}

// Turns that only one mesh has are false 0-features: removed, and the
// curves through them merged. The open square (four boundary links meeting
// at four turns) against itself rotated by 45 degrees about its centre: no
// corner has a partner, so each boundary merges into one loop; the two
// loops cross at 8 points only, so neither matches and both are removed.
TEST(FeatureMatchingTest, UnmatchedTurnsAreRemovedAndTheCurvesMerge) {
  const Fixture a = OpenSquare(8);
  const DetectionResult da = Detect(a);
  ASSERT_EQ(da.curves.size(), 4u);
  Fixture b = a;
  for (Point& p : b.mesh.positions) {
    const double x = p[0] - 0.5, y = p[1] - 0.5;
    p = {0.5 + (x - y) / std::sqrt(2.0), 0.5 + (x + y) / std::sqrt(2.0), p[2]};
  }
  const DetectionResult db = Detect(b);
  auto r = MatchFeatures(a.mesh, da, b.mesh, db, MatchOptions{});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_THAT(r->corners, ::testing::IsEmpty());
  EXPECT_THAT(r->curves, ::testing::IsEmpty());
  EXPECT_EQ(r->stats.corner_rounds, 2);
  for (const MatchSide* side : {&r->a, &r->b}) {
    ASSERT_EQ(side->unmatched_corners.size(), 4u);
    for (const UnmatchedCorner& c : side->unmatched_corners) {
      EXPECT_TRUE(c.removed);
      EXPECT_EQ(c.rank, 2);
      EXPECT_EQ(c.reason, UnmatchedReason::kNoCornerWithinTolerance);
    }
    ASSERT_EQ(side->unmatched_curves.size(), 1u);
    EXPECT_TRUE(side->unmatched_curves[0].curve.closed);  // Merged.
    EXPECT_EQ(side->unmatched_curves[0].curve.vertices.size(), 32u);
    EXPECT_TRUE(side->unmatched_curves[0].removed);
    EXPECT_THAT(side->curves, ::testing::IsEmpty());
    EXPECT_EQ(side->removed_edges, 32);
  }
}

TEST(FeatureMatchingTest, SameInputSameOutputAndSymmetricCounts) {
  const Fixture fa = ChamferCube(true, 0.5, 6), fb = ChamferCube(false, 0.5, 8);
  const DetectionResult da = Detect(fa), db = Detect(fb);
  auto r1 = MatchFeatures(fa.mesh, da, fb.mesh, db, MatchOptions{});
  auto r2 = MatchFeatures(fa.mesh, da, fb.mesh, db, MatchOptions{});
  auto swapped = MatchFeatures(fb.mesh, db, fa.mesh, da, MatchOptions{});
  ASSERT_TRUE(r1.ok() && r2.ok() && swapped.ok());
  ASSERT_EQ(r1->curves.size(), r2->curves.size());
  for (size_t i = 0; i < r1->curves.size(); ++i) {
    EXPECT_EQ(r1->curves[i].curve_a, r2->curves[i].curve_a);
    EXPECT_EQ(r1->curves[i].curve_b, r2->curves[i].curve_b);
    ASSERT_EQ(r1->curves[i].a_on_b.size(), r2->curves[i].a_on_b.size());
    for (size_t k = 0; k < r1->curves[i].a_on_b.size(); ++k) {
      EXPECT_EQ(r1->curves[i].a_on_b[k].t, r2->curves[i].a_on_b[k].t);
    }
  }
  EXPECT_EQ(r1->a.curves.size(), swapped->b.curves.size());
  EXPECT_EQ(r1->b.unmatched_curves.size(), swapped->a.unmatched_curves.size());
  EXPECT_EQ(r1->corners.size(), swapped->corners.size());
}

TEST(FeatureMatchingTest, ErrorsAndStop) {
  const Fixture f = Cube(2), g = Cube(3);
  const DetectionResult df = Detect(f), dg = Detect(g);
  MatchOptions bad;
  bad.curve_tolerance_rel = 0;
  auto r = MatchFeatures(f.mesh, df, g.mesh, dg, bad);
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(r.status().message()),
              ::testing::HasSubstr("curve_tolerance_rel"));
  bad = MatchOptions{};
  bad.corner_tolerance_rel = NAN;
  EXPECT_EQ(MatchFeatures(f.mesh, df, g.mesh, dg, bad).status().code(),
            absl::StatusCode::kInvalidArgument);

  // A detection of another mesh.
  r = MatchFeatures(f.mesh, dg, g.mesh, dg, MatchOptions{});
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(r.status().message()),
              ::testing::HasSubstr("detection a"));
  // A feature edge that is no edge of the mesh.
  DetectionResult forged = dg;
  forged.edges.push_back(
      FeatureEdge{0, static_cast<uint32_t>(dg.vertices - 1), 90});
  r = MatchFeatures(f.mesh, df, g.mesh, forged, MatchOptions{});
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(r.status().message()),
              ::testing::HasSubstr("not an edge of mesh b"));

  StopToken stop;
  stop.RequestStop();
  RunControl control;
  control.stop = &stop;
  EXPECT_EQ(MatchFeatures(f.mesh, df, g.mesh, dg, MatchOptions{}, control)
                .status()
                .code(),
            absl::StatusCode::kCancelled);
  StopToken late(absl::Now() - absl::Seconds(1));
  control.stop = &late;
  EXPECT_EQ(MatchFeatures(f.mesh, df, g.mesh, dg, MatchOptions{}, control)
                .status()
                .code(),
            absl::StatusCode::kDeadlineExceeded);
}

}  // namespace
}  // namespace ridgeline
