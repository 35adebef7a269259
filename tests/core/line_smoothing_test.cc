// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/line_smoothing.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/detect.h"
#include "core/mesh_intake.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr double kUpper = 40 * kRadPerDeg;

// A sheet folded along x = 0 by `fold_deg`, n x n squares over [-1, 1]^2:
// the crease is the column of vertices i = n / 2, edges j -> j + 1.
constexpr int kN = 8;
MeshArrays FoldedSheet(double fold_deg) {
  const double slope = std::tan(fold_deg / 2 * kRadPerDeg);
  return HeightFieldMesh([=](double x, double) { return slope * std::fabs(x); },
                         kN);
}
int CreaseEdge(const TriMesh& mesh, int j) {
  const int i = kN / 2;
  return EdgeBetween(mesh, j * (kN + 1) + i, (j + 1) * (kN + 1) + i);
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
}

TEST(LineSmoothingTest, CleanCreaseKeepsItsAngleAndFadesWhereItsLineEnds) {
  const TriMesh mesh = ToTriMesh(FoldedSheet(10));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const LineAverage line = AverageAlongLines(mesh, m, kUpper).value();
  for (int j = 0; j < kN; ++j) {
    const int e = CreaseEdge(mesh, j);
    ASSERT_GE(e, 0);
    EXPECT_NEAR(m.face_angle[e], 10 * kRadPerDeg, 1e-9);
    // The window is 2 * kLineSteps + 1 edges; the sheet's rim cuts it short
    // within kLineSteps of either end, and what is missing counts as 0.
    const int inside =
        1 + std::min(j, kLineSteps) + std::min(kN - 1 - j, kLineSteps);
    EXPECT_NEAR(line.crease_angle[e],
                10 * kRadPerDeg * inside / (2 * kLineSteps + 1), 1e-9)
        << "crease edge " << j;
    EXPECT_EQ(line.convexity[e], EdgeConvexity(mesh, m, e));
    EXPECT_NE(line.convexity[e], 0);
  }
  // Off the crease the sheet is flat, and stays so; the rim keeps pi.
  for (auto e : mesh.edges()) {
    if (mesh.is_boundary(e)) {
      EXPECT_EQ(line.crease_angle[e.idx()], M_PI);
    } else if (m.face_angle[e.idx()] == 0) {
      EXPECT_EQ(line.crease_angle[e.idx()], 0) << "edge " << e.idx();
    }
  }
  EXPECT_EQ(line.averaged_edges,
            static_cast<int64_t>(mesh.n_edges()) - 4 * kN);  // All but rim.
}

TEST(LineSmoothingTest, EdgesAtOrAboveUpperKeepTheirFaceAngle) {
  const TriMesh mesh = ToTriMesh(FoldedSheet(10));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const LineAverage line = AverageAlongLines(mesh, m, 5 * kRadPerDeg).value();
  for (int j = 0; j < kN; ++j) {
    const int e = CreaseEdge(mesh, j);
    EXPECT_EQ(line.crease_angle[e], m.face_angle[e]);
  }
}

// A fold that is sharp (50 degrees) along most of its line and shallower
// (about 25 degrees) in its middle rows, as noise leaves a sharp line: the
// middle edges continue straight into theta_u-strong edges, so they lie on
// a sharp line and keep their face angle instead of a window cut short at
// the sharp edges (a fifth of it).
TEST(LineSmoothingTest, EdgesOnASharpLineKeepTheirFaceAngle) {
  const double sharp = std::tan(25 * kRadPerDeg);
  const double shallow = std::tan(12.5 * kRadPerDeg);
  const TriMesh mesh = ToTriMesh(HeightFieldMesh(
      [=](double x, double y) {
        return (std::fabs(y) < 0.3 ? shallow : sharp) * std::fabs(x);
      },
      kN));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const LineAverage line = AverageAlongLines(mesh, m, kUpper).value();
  int below_upper = 0;
  for (int j = 0; j < kN; ++j) {
    const int e = CreaseEdge(mesh, j);
    ASSERT_GE(e, 0);
    EXPECT_EQ(line.crease_angle[e], m.face_angle[e]) << "crease edge " << j;
    EXPECT_EQ(line.convexity[e], EdgeConvexity(mesh, m, e));
    if (m.face_angle[e] < kUpper) {
      ++below_upper;
      EXPECT_GT(m.face_angle[e], 20 * kRadPerDeg) << "crease edge " << j;
    }
  }
  // Averaged, their windows would stop at the sharp edges and read a fifth.
  // They do not count as averaged: besides the rim, neither the crease nor
  // (at least) the kept edges are.
  ASSERT_GE(below_upper, 2);
  EXPECT_LT(line.averaged_edges,
            static_cast<int64_t>(mesh.n_edges()) - 4 * kN - kN + below_upper);
}

// A flat 12-gon fan of radius 1 and a ring sloping down from its rim by
// `slope_deg` to radius 2: the rim is a crease of `slope_deg` that turns by
// 30 degrees at each vertex, as a chamfer circle of a coarse mesh does.
// Vertices: 0 the centre, 1 + i the rim, 13 + i the outer ring. With
// `shift_deg`, every third vertex of both circles moves round by that much:
// the rim then turns by 30, 30 - shift / 2 and 30 + shift / 2 in turn, not
// steadily (every second vertex would keep the turns equal; each
// trapezoid stays planar: its four corners lie on two lines of one cone).
MeshArrays SlopedRing(double slope_deg, double shift_deg = 0) {
  constexpr int k = 12;
  MeshArrays m = DiskMesh(k);
  for (int i = 0; i < k; i += 3) {
    const double a = 2 * M_PI * i / k + shift_deg * kRadPerDeg;
    m.positions[1 + i] = {std::cos(a), std::sin(a), 0};
  }
  // The trapezoids' planes fall by `drop` over their height, 1 x cos(pi/k).
  const double drop = std::tan(slope_deg * kRadPerDeg) * std::cos(M_PI / k);
  for (int i = 0; i < k; ++i) {
    const double a =
        2 * M_PI * i / k + (i % 3 == 0 ? shift_deg * kRadPerDeg : 0);
    m.positions.push_back({2 * std::cos(a), 2 * std::sin(a), -drop});
  }
  for (uint32_t i = 0; i < k; ++i) {
    const uint32_t j = (i + 1) % k;
    m.triangles.push_back({1 + i, 13 + i, 13 + j});
    m.triangles.push_back({1 + i, 13 + j, 1 + j});
  }
  return m;
}

// Round a coarse curve: no rim edge has a straight continuation (the rim
// turns by 30 degrees), so straight lines damp the rim to a fifth of its
// 35 degrees; with round_lines the window follows the rim and keeps it.
// The ring's diagonals are flat (each trapezoid is planar) and stay so.
TEST(LineSmoothingTest, RoundLinesFollowACoarseCircleStraightLinesDampIt) {
  const TriMesh mesh = ToTriMesh(SlopedRing(35));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const LineAverage straight = AverageAlongLines(mesh, m, kUpper).value();
  const LineAverage round =
      AverageAlongLines(mesh, m, kUpper, nullptr, {}, true).value();
  for (int i = 0; i < 12; ++i) {
    const int e = EdgeBetween(mesh, 1 + i, 1 + (i + 1) % 12);
    ASSERT_GE(e, 0);
    ASSERT_NEAR(m.face_angle[e], 35 * kRadPerDeg, 1e-9);
    EXPECT_NEAR(straight.crease_angle[e], 7 * kRadPerDeg, 1e-9) << i;
    EXPECT_NEAR(round.crease_angle[e], 35 * kRadPerDeg, 1e-9) << i;
    EXPECT_EQ(round.convexity[e], 1) << i;
    const int diagonal = EdgeBetween(mesh, 1 + i, 13 + (i + 1) % 12);
    EXPECT_LT(round.crease_angle[diagonal], 1e-9) << i;
  }
}

// A path that does not turn steadily is no CAD curve (the facet edges of a
// coarse smooth surface): an uneven rim is damped as straight lines damp it.
TEST(LineSmoothingTest, RoundLinesFollowOnlyASteadyTurn) {
  const TriMesh mesh = ToTriMesh(SlopedRing(35, 12));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const LineAverage round =
      AverageAlongLines(mesh, m, kUpper, nullptr, {}, true).value();
  for (int i = 0; i < 12; ++i) {
    const int e = EdgeBetween(mesh, 1 + i, 1 + (i + 1) % 12);
    ASSERT_GT(m.face_angle[e], 30 * kRadPerDeg);
    EXPECT_NEAR(round.crease_angle[e], m.face_angle[e] / 5, 1e-9) << i;
  }
}

// Below kLineRoundMinDeg an edge may be noise: a 15-degree rim is damped
// with round_lines as without.
TEST(LineSmoothingTest, RoundLinesLeaveEdgesNoiseCanBendAlone) {
  const TriMesh mesh = ToTriMesh(SlopedRing(15));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const LineAverage round =
      AverageAlongLines(mesh, m, kUpper, nullptr, {}, true).value();
  for (int i = 0; i < 12; ++i) {
    const int e = EdgeBetween(mesh, 1 + i, 1 + (i + 1) % 12);
    EXPECT_NEAR(round.crease_angle[e], 3 * kRadPerDeg, 1e-9) << i;
  }
}

// The reason for the stage: under 5% vertex noise a 25-degree chamfer's
// edges and the flat edges overlap in face angle, and along lines they
// separate.
TEST(LineSmoothingTest, SeparatesANoisyShallowChamferFromFlatNoise) {
  const Fixture f = WithNormalNoise(ChamferedBox(25, 12), 0.05, 7);
  const absl::StatusOr<IntakeMesh> intake = BuildIntakeMesh(f.mesh);
  ASSERT_TRUE(intake.ok());
  const TriMesh& mesh = intake->mesh;
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  // So they do with walks round curves (round_lines): noise bends no edge
  // so far, and the chamfer's lines are straight; and with lines between
  // corners averaged over themselves (corner_lines).
  for (const int variant : {0, 1, 2}) {
    const bool round_lines = variant >= 1, corner_lines = variant == 2;
    const LineAverage line = AverageAlongLines(mesh, m, kUpper, nullptr, {},
                                               round_lines, false, corner_lines)
                                 .value();
    std::vector<double> raw_chamfer, raw_flat, line_chamfer, line_flat;
    for (auto e : mesh.edges()) {
      if (mesh.is_boundary(e)) continue;
      const auto& id = intake->input_vertex;
      const bool truth =
          f.truth.edges.count(MakePair(id[e.v0().idx()], id[e.v1().idx()])) > 0;
      if (truth && m.face_angle[e.idx()] >= kUpper) continue;  // Not shallow.
      (truth ? raw_chamfer : raw_flat).push_back(m.face_angle[e.idx()]);
      (truth ? line_chamfer : line_flat).push_back(line.crease_angle[e.idx()]);
    }
    ASSERT_GT(raw_chamfer.size(), 40u);
    EXPECT_LT(Quantile(raw_chamfer, 0.1), Quantile(raw_flat, 0.99));
    EXPECT_GT(Quantile(line_chamfer, 0.1), Quantile(line_flat, 0.99))
        << variant;
  }
}

// A chamfered box's mitre is a line of two edges between two corners (the
// top's, where the ring's two sides meet it, and the box's, where two
// sharp edges and the vertical do). Over the full window it reads 2/5 of
// its angle: the 18-degree chamfer's mitres fold by 25.2 degrees and read
// 10, below the noisy crisp floor. corner_lines keeps a mitre's own mean
// only on noisy ground (line_corners.h): on the clean box nothing changes
// (a clean mesh is averaged only where local_noise reads it noisy, and a
// coarse export read so is no ground to trust a two-edge line on).
TEST(LineSmoothingTest, CornerLinesLeaveCleanGroundAlone) {
  const TriMesh mesh = ToTriMesh(ChamferedBox(18, 8).mesh);
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const LineAverage plain =
      AverageAlongLines(mesh, m, kUpper, nullptr, {}, true, false, false)
          .value();
  const LineAverage corner =
      AverageAlongLines(mesh, m, kUpper, nullptr, {}, true, false, true)
          .value();
  EXPECT_EQ(corner.crease_angle, plain.crease_angle);
  EXPECT_EQ(corner.convexity, plain.convexity);
}

// Under 2% noise (the box's vertex ids kept) the mitres' own means pass the
// noisy crisp floor where the full window's do not. Over four seeds 18 of
// the 32 mitre edges do, and none without the rule.
TEST(LineSmoothingTest, CornerLinesKeepANoisyMitre) {
  const Fixture clean = ChamferedBox(18, 8);
  const TriMesh flat = ToTriMesh(clean.mesh);
  const MeshMeasures m0 = ComputeMeasures(flat, {}).value();
  const double mitre =
      std::acos(std::pow(std::cos(18 * kRadPerDeg), 2));  // 25.2 deg.
  std::vector<std::pair<int, int>> mitres;
  for (auto e : flat.edges()) {
    const double z0 = flat.point(e.v0())[2], z1 = flat.point(e.v1())[2];
    if (std::fabs(m0.face_angle[e.idx()] - mitre) < 1e-6 &&
        std::fabs(z0 - z1) > 1e-9) {
      mitres.push_back({e.v0().idx(), e.v1().idx()});
    }
  }
  ASSERT_EQ(mitres.size(), 8u);
  int kept[2] = {0, 0};  // Without, with corner_lines.
  for (const uint64_t seed : {1, 2, 3, 4}) {
    const TriMesh mesh = ToTriMesh(WithNormalNoise(clean, 0.02, seed).mesh);
    const MeshMeasures m = ComputeMeasures(mesh, {}).value();
    for (const bool corner_lines : {false, true}) {
      const LineAverage line = AverageAlongLines(mesh, m, kUpper, nullptr, {},
                                                 true, false, corner_lines)
                                   .value();
      for (const auto& [a, b] : mitres) {
        const int e = EdgeBetween(mesh, a, b);
        ASSERT_GE(e, 0);
        kept[corner_lines] +=
            line.crease_angle[e] >= kNoisyCrispMinDeg * kRadPerDeg;
      }
    }
  }
  EXPECT_LE(kept[0], 4);
  EXPECT_GE(kept[1], 16);
}

TEST(LineSmoothingTest,
     DetectorAveragesOnlyOnNoisyMeshesAndOnlyWithAdaptiveRules) {
  const Fixture clean = ChamferedBox(25, 12);
  const Fixture noisy = WithNormalNoise(clean, 0.05, 7);
  EXPECT_EQ(DetectFeatures(clean.mesh, DetectOptions())
                .value()
                .stats.line_averaged_edges,
            0);
  EXPECT_GT(DetectFeatures(noisy.mesh, DetectOptions())
                .value()
                .stats.line_averaged_edges,
            0);
  EXPECT_EQ(DetectFeatures(noisy.mesh, DetectOptions::Paper())
                .value()
                .stats.line_averaged_edges,
            0);
}

TEST(LineSmoothingTest, StopsWhenAsked) {
  const TriMesh mesh = ToTriMesh(FoldedSheet(10));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  StopToken stop;
  stop.RequestStop();
  EXPECT_EQ(AverageAlongLines(mesh, m, kUpper, &stop).status().code(),
            absl::StatusCode::kCancelled);
}

}  // namespace
}  // namespace ridgeline
