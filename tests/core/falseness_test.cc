// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/falseness.h"

#include <cmath>

#include "core/angles.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kDefect{80 * kRadPerDeg, 20 * kRadPerDeg, 3};
constexpr int kN = 10;  // A flat 10 x 10 grid: ids j * 11 + i.

int Id(int i, int j) { return j * (kN + 1) + i; }

Subcurve Row(const TriMesh& mesh, int j, int i0, int i1) {
  Subcurve s;
  for (int i = i0; i <= i1; ++i) s.vertices.push_back(Id(i, j));
  for (int i = i0; i < i1; ++i) {
    s.edges.push_back(EdgeBetween(mesh, Id(i, j), Id(i + 1, j)));
  }
  return s;
}

class FalsenessTest : public ::testing::Test {
 protected:
  FalsenessTest()
      : mesh_(
            ToTriMesh(HeightFieldMesh([](double, double) { return 0.0; }, kN))),
        defect_(mesh_.n_vertices(), 0.0),
        known_(mesh_.n_vertices(), 0),
        angle_(mesh_.n_edges(), 0.0),
        feature_(mesh_.n_edges(), 0) {}
  // Asserts the grid edge (a, b) as a known feature of face angle `deg`.
  void Known(int a, int b, double deg) {
    const int e = EdgeBetween(mesh_, a, b);
    feature_[e] = 1;
    angle_[e] = deg * kRadPerDeg;
    known_[a] = known_[b] = 1;
  }
  void SetAngle(const Subcurve& s, double deg) {
    for (int e : s.edges) angle_[e] = deg * kRadPerDeg;
  }
  AngleDefectStrength Strength() {
    return AngleDefectStrength(mesh_, defect_, kDefect);
  }
  TriMesh mesh_;
  std::vector<double> defect_;
  std::vector<uint8_t> known_;
  std::vector<double> angle_;
  std::vector<uint8_t> feature_;
};

TEST_F(FalsenessTest, ThreeEdgesWithWeakUnknownEndsAreShortFalse) {
  const Subcurve s = Row(mesh_, 5, 3, 6);
  AngleDefectStrength strength = Strength();
  EXPECT_TRUE(IsShortFalse(s, known_, strength, 6));   // 3 < 2 * 6.
  EXPECT_FALSE(IsShortFalse(s, known_, strength, 1));  // 3 >= 2 * 1.
}

TEST_F(FalsenessTest, StrongEndsAndKnownEndsSaveShortSubcurves) {
  const Subcurve s = Row(mesh_, 5, 3, 6);
  defect_[Id(3, 5)] = 90 * kRadPerDeg;  // One strong end: b = 1, 3 < 6 still.
  {
    AngleDefectStrength strength = Strength();
    EXPECT_TRUE(IsShortFalse(s, known_, strength, 6));
    EXPECT_FALSE(IsShortFalse(s, known_, strength, 3));
  }
  defect_[Id(6, 5)] = 90 * kRadPerDeg;  // Both strong: b = 0.
  {
    AngleDefectStrength strength = Strength();
    EXPECT_FALSE(IsShortFalse(s, known_, strength, 6));
  }
  defect_[Id(3, 5)] = defect_[Id(6, 5)] = 0;
  known_[Id(3, 5)] = known_[Id(6, 5)] = 1;  // Both ends on known features.
  AngleDefectStrength strength = Strength();
  EXPECT_FALSE(IsShortFalse(s, known_, strength, 6));
}

TEST_F(FalsenessTest, SharpTurnAtAnEndCountsAsStrong) {
  Subcurve s = Row(mesh_, 5, 3, 6);
  s.corner_front = true;  // b = 1: 3 < 6 but 3 >= 3.
  AngleDefectStrength strength = Strength();
  EXPECT_TRUE(IsShortFalse(s, known_, strength, 6));
  EXPECT_FALSE(IsShortFalse(s, known_, strength, 3));
  s.corner_back = true;  // b = 0.
  EXPECT_FALSE(IsShortFalse(s, known_, strength, 6));
}

TEST_F(FalsenessTest, CurveAlongsideAKnownFeatureIsLongFalse) {
  for (int i = 0; i < kN; ++i) Known(Id(i, 4), Id(i + 1, 4), 60);
  SetAngle(Row(mesh_, 5, 1, 9), 20);
  SetAngle(Row(mesh_, 6, 1, 9), 20);
  AngleDefectStrength strength = Strength();
  EXPECT_TRUE(IsLongFalse(mesh_, Row(mesh_, 5, 1, 9), known_, strength, angle_,
                          feature_));
  // Two rows away: not every vertex touches the feature.
  EXPECT_FALSE(IsLongFalse(mesh_, Row(mesh_, 6, 1, 9), known_, strength, angle_,
                           feature_));
}

TEST_F(FalsenessTest, NearnessIsReadPastLinePoints) {
  // A 1-to-4 split of a boundary layer one row from a known curve: row 5
  // holds the midpoints of the bent edges across (line points), and every
  // other vertex of row 6 is the midpoint of a bent row edge.
  for (int i = 0; i < kN; ++i) Known(Id(i, 4), Id(i + 1, 4), 60);
  const Subcurve s = Row(mesh_, 6, 2, 8);
  SetAngle(s, 20);
  for (int i = 2; i <= 8; i += 2) {
    angle_[EdgeBetween(mesh_, Id(i, 4), Id(i, 5))] = 20 * kRadPerDeg;
    angle_[EdgeBetween(mesh_, Id(i, 5), Id(i, 6))] = 20 * kRadPerDeg;
  }
  AngleDefectStrength strength = Strength();
  EXPECT_FALSE(IsLongFalse(mesh_, s, known_, strength, angle_, feature_));
  EXPECT_TRUE(
      IsLongFalse(mesh_, s, known_, strength, angle_, feature_, {}, &angle_));
  // A vertex of the surface two rows off (no line point between) is far.
  angle_[EdgeBetween(mesh_, Id(5, 6), Id(5, 7))] = 20 * kRadPerDeg;
  EXPECT_FALSE(
      IsLongFalse(mesh_, s, known_, strength, angle_, feature_, {}, &angle_));
}

TEST_F(FalsenessTest, EquallySharpParallelCurveIsAThinWallAndKept) {
  for (int i = 0; i < kN; ++i) Known(Id(i, 4), Id(i + 1, 4), 90);
  const Subcurve s = Row(mesh_, 5, 1, 9);
  SetAngle(s, 85);
  AngleDefectStrength strength = Strength();
  EXPECT_FALSE(IsLongFalse(mesh_, s, known_, strength, angle_, feature_));
  SetAngle(s, 30);  // Under half as sharp: the weaker parallel goes.
  EXPECT_TRUE(IsLongFalse(mesh_, s, known_, strength, angle_, feature_));
}

TEST_F(FalsenessTest, UniformlyCrispChamferBesideASquareEdgeIsKept) {
  // A 45-degree chamfer one row from a 90-degree edge, as CAD meshers make
  // them: under half as sharp on the mean, but crisp along its whole length.
  for (int i = 0; i < kN; ++i) Known(Id(i, 4), Id(i + 1, 4), 90);
  const Subcurve s = Row(mesh_, 5, 1, 9);
  SetAngle(s, 44.8);
  AngleDefectStrength strength = Strength();
  EXPECT_FALSE(IsLongFalse(mesh_, s, known_, strength, angle_, feature_));
  // The paper's rule (no feature edges to compare with) still drops it.
  EXPECT_TRUE(IsLongFalse(mesh_, s, known_, strength, angle_, {}));
  // One soft edge below kUniformCreaseDeg: a boundary layer, not a crease.
  angle_[s.edges[4]] = (kUniformCreaseDeg - 5) * kRadPerDeg;
  EXPECT_TRUE(IsLongFalse(mesh_, s, known_, strength, angle_, feature_));
}

TEST_F(FalsenessTest, CrispCurveBesideASquareEdgeIsKept) {
  // A nut's 30-degree chamfer circle (27 in the mesh) one row from a
  // 90-degree edge: under kUniformCreaseDeg, but every edge crisp.
  for (int i = 0; i < kN; ++i) Known(Id(i, 4), Id(i + 1, 4), 90);
  const Subcurve s = Row(mesh_, 5, 1, 9);
  SetAngle(s, 27);
  std::vector<uint8_t> crisp(mesh_.n_edges(), 0);
  for (int e : s.edges) crisp[e] = 1;
  AngleDefectStrength strength = Strength();
  EXPECT_TRUE(IsLongFalse(mesh_, s, known_, strength, angle_, feature_));
  EXPECT_FALSE(
      IsLongFalse(mesh_, s, known_, strength, angle_, feature_, crisp));
  // The paper's rule (no feature edges) ignores crispness.
  EXPECT_TRUE(IsLongFalse(mesh_, s, known_, strength, angle_, {}, crisp));
  // One edge that does not stand out from its neighbours: a boundary layer.
  crisp[s.edges[4]] = 0;
  EXPECT_TRUE(IsLongFalse(mesh_, s, known_, strength, angle_, feature_, crisp));
  // Unless it is a uniform crease on its own.
  angle_[s.edges[4]] = kUniformCreaseDeg * kRadPerDeg;
  EXPECT_FALSE(
      IsLongFalse(mesh_, s, known_, strength, angle_, feature_, crisp));
}

TEST_F(FalsenessTest, KnownOrStrongEndKeepsAParallelCurve) {
  for (int i = 0; i < kN; ++i) Known(Id(i, 4), Id(i + 1, 4), 60);
  known_[Id(9, 5)] = 1;
  {
    AngleDefectStrength strength = Strength();
    EXPECT_FALSE(IsLongFalse(mesh_, Row(mesh_, 5, 1, 9), known_, strength,
                             angle_, feature_));
  }
  known_[Id(9, 5)] = 0;
  defect_[Id(1, 5)] = 90 * kRadPerDeg;
  AngleDefectStrength strength = Strength();
  EXPECT_FALSE(IsLongFalse(mesh_, Row(mesh_, 5, 1, 9), known_, strength, angle_,
                           feature_));
}

TEST_F(FalsenessTest, ClosedLoopIsKeptUnlessItHugsAKnownFeature) {
  // The square loop round the grid cell block (3..6) x (3..6).
  Subcurve loop;
  loop.closed = true;
  auto add = [&](int i, int j) { loop.vertices.push_back(Id(i, j)); };
  for (int i = 3; i < 6; ++i) add(i, 3);
  for (int j = 3; j < 6; ++j) add(6, j);
  for (int i = 6; i > 3; --i) add(i, 6);
  for (int j = 6; j > 3; --j) add(3, j);
  add(3, 3);
  for (size_t k = 0; k + 1 < loop.vertices.size(); ++k) {
    loop.edges.push_back(
        EdgeBetween(mesh_, loop.vertices[k], loop.vertices[k + 1]));
  }
  {
    AngleDefectStrength strength = Strength();
    EXPECT_FALSE(IsShortFalse(loop, known_, strength, 6));
    EXPECT_FALSE(IsLongFalse(mesh_, loop, known_, strength, angle_, feature_));
  }
  // A much sharper known feature loop just outside it, round (2..7)^2.
  for (int k = 2; k < 7; ++k) {
    Known(Id(k, 2), Id(k + 1, 2), 90);
    Known(Id(k, 7), Id(k + 1, 7), 90);
    Known(Id(2, k), Id(2, k + 1), 90);
    Known(Id(7, k), Id(7, k + 1), 90);
  }
  for (int e : loop.edges) angle_[e] = 20 * kRadPerDeg;
  AngleDefectStrength strength = Strength();
  EXPECT_TRUE(IsLongFalse(mesh_, loop, known_, strength, angle_, feature_));
}

// The column piece at i from row j0 to row j1.
Subcurve Column(const TriMesh& mesh, int i, int j0, int j1) {
  Subcurve s;
  for (int j = j0; j <= j1; ++j) s.vertices.push_back(Id(i, j));
  for (int j = j0; j < j1; ++j) {
    s.edges.push_back(EdgeBetween(mesh, Id(i, j), Id(i, j + 1)));
  }
  return s;
}

TEST_F(FalsenessTest, WeakRungAcrossABandBetweenTwoCreasesIsFalse) {
  // Two known 60-degree rows, 3 and 5, and a 2-edge column piece between
  // them in their middles: a facet edge across a narrow band.
  for (int i = 0; i < kN; ++i) {
    Known(Id(i, 3), Id(i + 1, 3), 60);
    Known(Id(i, 5), Id(i + 1, 5), 60);
  }
  const Subcurve rung = Column(mesh_, 4, 3, 5);
  SetAngle(rung, 10);
  AngleDefectStrength strength = Strength();
  EXPECT_TRUE(IsRung(mesh_, rung, angle_, feature_));
  // Long-falseness alone keeps it, with or without `feature`: both ends
  // are known. The detector asks IsRung beside it (Rules::rungs).
  EXPECT_FALSE(IsLongFalse(mesh_, rung, known_, strength, angle_, feature_));
  EXPECT_FALSE(IsLongFalse(mesh_, rung, known_, strength, angle_, {}));
  SetAngle(rung, 35);  // Over half as sharp as the rows: a real crease.
  EXPECT_FALSE(IsRung(mesh_, rung, angle_, feature_));
}

TEST_F(FalsenessTest, PieceEndingAtACornerOrTooLongIsNoRung) {
  for (int i = 0; i < kN; ++i) Known(Id(i, 5), Id(i + 1, 5), 60);
  for (int i = 0; i < 4; ++i) Known(Id(i, 2), Id(i + 1, 2), 60);
  Known(Id(4, 2), Id(4, 1), 60);  // Row 2 turns down at (4, 2): a corner.
  Subcurve piece = Column(mesh_, 4, 2, 5);
  SetAngle(piece, 10);
  EXPECT_FALSE(IsRung(mesh_, piece, angle_, feature_));
  // Row 1 straight through (4, 1), but the piece has 4 edges: too long.
  for (int i = 0; i < kN; ++i) Known(Id(i, 1), Id(i + 1, 1), 60);
  piece = Column(mesh_, 7, 1, 5);
  SetAngle(piece, 10);
  EXPECT_FALSE(IsRung(mesh_, piece, angle_, feature_));
  // (7, 2) is on no known curve.
  EXPECT_FALSE(IsRung(mesh_, Column(mesh_, 7, 2, 5), angle_, feature_));
}

// A thin band meshed as a CAD tessellator meshes a narrow chamfer: two
// lines of 4 edges of 30 units each, 0.5 apart, beside a fine 20 x 20 grid
// of spacing 1 (the rest of the part). The median edge is the grid's.
MeshArrays BandBesideFineGrid() {
  MeshArrays m =
      HeightFieldMesh([](double, double) { return 0.0; }, 20, 0, 20, 0, 20);
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  for (int side = 0; side < 2; ++side) {
    for (int i = 0; i <= 4; ++i) {
      m.positions.push_back({30.0 * i, -5.0 - 0.5 * side, 0.0});
    }
  }
  for (uint32_t i = 0; i < 4; ++i) {
    m.triangles.push_back({base + i, base + i + 1, base + 5 + i + 1});
    m.triangles.push_back({base + i, base + 5 + i + 1, base + 5 + i});
  }
  return m;
}

TEST(ShortByLengthTest, LongLineOfFewEdgesIsNotShortFalse) {
  const TriMesh mesh = ToTriMesh(BandBesideFineGrid());
  EXPECT_DOUBLE_EQ(MedianEdgeLength(mesh), 1.0);
  const int base = 21 * 21;
  Subcurve band;
  for (int i = 0; i <= 4; ++i) band.vertices.push_back(base + i);
  for (int i = 0; i < 4; ++i) {
    band.edges.push_back(EdgeBetween(mesh, base + i, base + i + 1));
  }
  const double length = PieceLengthInEdges(mesh, band, 1.0);
  EXPECT_DOUBLE_EQ(length, 120.0);
  const std::vector<double> defect(mesh.n_vertices(), 0.0);
  const std::vector<uint8_t> known(mesh.n_vertices(), 0);
  AngleDefectStrength strength(mesh, defect, kDefect);
  // 4 edges < 2 * 6 by count, but 120 median edges long.
  EXPECT_TRUE(IsShortFalse(band, known, strength, 6));
  EXPECT_FALSE(IsShortFalse(band, known, strength, 6, true, length));
  // Four grid edges are four median edges long: short either way.
  Subcurve grid;
  for (int i = 3; i <= 7; ++i) grid.vertices.push_back(5 * 21 + i);
  for (int i = 3; i < 7; ++i) {
    grid.edges.push_back(EdgeBetween(mesh, 5 * 21 + i, 5 * 21 + i + 1));
  }
  const double grid_length = PieceLengthInEdges(mesh, grid, 1.0);
  EXPECT_DOUBLE_EQ(grid_length, 4.0);
  EXPECT_TRUE(IsShortFalse(grid, known, strength, 6, true, grid_length));
  EXPECT_DOUBLE_EQ(PieceLengthInEdges(mesh, band, 0.0), 0.0);
}

// A strip whose lower row is four short edges (0.25) and one long (9): a
// fillet's mitre running into a long straight line.
TEST(ShortByLengthTest, EdgeSamplesCountShortAndLongEdgesEach) {
  MeshArrays m;
  const double xs[] = {0, 0.25, 0.5, 0.75, 1, 10};
  for (int row = 0; row < 2; ++row) {
    for (double x : xs) m.positions.push_back({x, double(row), 0.0});
  }
  for (uint32_t i = 0; i < 5; ++i) {
    m.triangles.push_back({i, i + 1, i + 7});
    m.triangles.push_back({i, i + 7, i + 6});
  }
  const TriMesh mesh = ToTriMesh(m);
  Subcurve piece;
  for (int i = 0; i < 6; ++i) piece.vertices.push_back(i);
  for (int i = 0; i < 5; ++i)
    piece.edges.push_back(EdgeBetween(mesh, i, i + 1));
  EXPECT_DOUBLE_EQ(PieceLengthInEdges(mesh, piece, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(PieceSamples(mesh, piece, 1.0), 4 + 9.0);
  EXPECT_DOUBLE_EQ(PieceSamples(mesh, piece, 0.0), 0.0);
  const std::vector<double> defect(mesh.n_vertices(), 0.0);
  const std::vector<uint8_t> known(mesh.n_vertices(), 0);
  AngleDefectStrength strength(mesh, defect, kDefect);
  // Two weak ends ask 12: 5 edges and 10 median edges are short, 13
  // samples are not.
  EXPECT_TRUE(IsShortFalse(piece, known, strength, 6, true, 10.0));
  EXPECT_FALSE(IsShortFalse(piece, known, strength, 6, true,
                            PieceSamples(mesh, piece, 1.0)));
  // Edges as long as the unit read as their count.
  Subcurve even;
  even.vertices = {6, 7, 8, 9, 10};
  for (int i = 6; i < 10; ++i)
    even.edges.push_back(EdgeBetween(mesh, i, i + 1));
  EXPECT_DOUBLE_EQ(PieceSamples(mesh, even, 0.25), 4.0);
}

}  // namespace
}  // namespace ridgeline
