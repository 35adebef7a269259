// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/local_noise.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/mesh_file_reader.h"
#include "core/mesh_intake.h"
#include "core/straight_lines.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// A deterministic offset in [-1, 1] for vertex i and axis k.
double Jitter(size_t i, int k) {
  uint64_t x = (i + 1) * 0x9E3779B97F4A7C15ull +
               static_cast<uint64_t>(k) * 0xBF58476D1CE4E5B9ull;
  x ^= x >> 31;
  x *= 0x94D049BB133111EBull;
  x ^= x >> 29;
  return static_cast<double>(x % 2001) / 1000.0 - 1.0;
}

// The 8 x 8 grid cube with every vertex above z = `above` moved by up to
// 5% of the grid step on each axis.
MeshArrays CubeNoisyAbove(double above) {
  MeshArrays m = CubeMesh(8);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    if (m.positions[i][2] <= above) continue;
    for (int k = 0; k < 3; ++k) m.positions[i][k] += 0.05 / 8 * Jitter(i, k);
  }
  return m;
}

LocalNoise Find(const TriMesh& mesh) {
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  return FindLocalNoise(mesh, m).value();
}

TEST(LocalNoiseTest, CleanMeshesHaveNone) {
  for (const MeshArrays& arrays :
       {CubeMesh(8), PrismMesh(RegularPolygon(24), 2.0),
        // A ring's profile: outer chamfer, narrow top, inner chamfer.
        PrismMesh({{0, 0}, {0.3, 0}, {0.3, 0.9}, {0.2, 1}, {0.1, 1}, {0, 0.9}},
                  1.0)}) {
    const TriMesh mesh = ToTriMesh(arrays);
    EXPECT_EQ(Find(mesh).noisy_vertices, 0);
  }
}

// The edges not flat are listed where few (a clean mesh: exactly those not
// below kNoiseFlatDeg, ascending) and not at all where most are (noise
// everywhere): a later stage reads the list instead of scanning.
TEST(LocalNoiseTest, NotFlatEdgesAreListedWhereFew) {
  const TriMesh clean = ToTriMesh(CubeMesh(8));
  const MeshMeasures m = ComputeMeasures(clean, {}).value();
  const LocalNoise noise = FindLocalNoise(clean, m).value();
  std::vector<int> expected;
  for (size_t e = 0; e < m.face_angle.size(); ++e) {
    if (!(m.face_angle[e] < DegToRad(kNoiseFlatDeg))) {
      expected.push_back(static_cast<int>(e));
    }
  }
  ASSERT_TRUE(noise.not_flat_known);
  EXPECT_FALSE(expected.empty());
  EXPECT_LE(expected.size() * kNotFlatSparseShare, m.face_angle.size());
  EXPECT_EQ(noise.not_flat, expected);
  // Edge contrast judges the same edges from the list as from its own scan.
  const UrlThresholds face{40 * kRadPerDeg, 5 * kRadPerDeg, 4};
  const EdgeContrast scanned =
      ClassifyEdgeContrast(clean, m, m.face_angle, face).value();
  const EdgeContrast listed =
      ClassifyEdgeContrast(clean, m, m.face_angle, face, nullptr, nullptr,
                           nullptr, {}, &noise.not_flat)
          .value();
  EXPECT_FALSE(scanned.judged.empty());
  EXPECT_EQ(listed.judged, scanned.judged);
  EXPECT_EQ(listed.crisp, scanned.crisp);
  EXPECT_EQ(listed.smooth_turning, scanned.smooth_turning);
  const Fixture noisy = WithNormalNoise(ChamferedBox(25, 12), 0.05, 7);
  const TriMesh mesh = BuildIntakeMesh(noisy.mesh).value().mesh;
  EXPECT_FALSE(Find(mesh).not_flat_known);
}

// How many coordinates of a CubeMesh vertex are 0 or 1: 2 or 3 on the
// cube's edges.
int OnSides(const TriMesh::Point& p) {
  int n = 0;
  for (int k = 0; k < 3; ++k) n += p[k] == 0 || p[k] == 1;
  return n;
}

// The clean lower faces have no noise. The cube's straight edges are left
// out of the count: a straight crease is one edge of the geometry however
// many vertices split it (straight_lines.h), so the clean part of a
// vertical edge lies next to the noise above, and a corner whose line
// reaches it may be noisy, with the lines that end at that corner.
TEST(LocalNoiseTest, NoiseIsFoundWhereItIsAndOnlyThere) {
  const TriMesh mesh = ToTriMesh(CubeNoisyAbove(0.5));
  const LocalNoise noise = Find(mesh);
  int low = 0, low_noisy = 0, high = 0, high_noisy = 0;
  for (auto v : mesh.vertices()) {
    const double z = mesh.point(v)[2];
    if (z < 0.3) {
      if (OnSides(mesh.point(v)) >= 2) continue;
      ++low;
      low_noisy += noise.noisy_vertex[v.idx()];
    } else if (z > 0.7) {
      ++high;
      high_noisy += noise.noisy_vertex[v.idx()];
    }
  }
  EXPECT_EQ(low_noisy, 0) << "of " << low;
  EXPECT_GE(high_noisy, 0.7 * high);
  for (auto e : mesh.edges()) {
    const bool end_noisy =
        noise.noisy_vertex[e.v0().idx()] || noise.noisy_vertex[e.v1().idx()];
    EXPECT_EQ(noise.noisy_edge[e.idx()] == 1, end_noisy);
  }
}

// Noise everywhere on a box with a 25-degree chamfer three faces wide: the
// vertices on the chamfer's lines, whose own edges bend one way and whose
// neighbours are half on the narrow chamfer, are noisy too, so that curves
// arriving there grow by the noisy rules.
// Crease sides (DetectOptions::Rules::crease_sides): the coarse thrust
// washer of tests/data/cad_holdout13 (a clean BRepMesh export) has its
// 30-degree chamfer cone meet an oil groove's concave cylinder in a crease
// of 30-38 degrees; that crease's vertices see the cone's facet edges
// bend one way and the groove's the other, and read noisy without the
// rule. With it they do not; the noisy cube keeps its reading.
TEST(LocalNoiseTest, OneWaySidesOfAShallowCreaseAreNoNoise) {
  const auto washer = ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) +
                                   "/cad_holdout13/thrust_washer_angle20.stl");
  ASSERT_TRUE(washer.ok()) << washer.status();
  const double upper = 40 * kRadPerDeg;
  const TriMesh mesh = ToTriMesh(*washer);
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  EXPECT_GT(FindLocalNoise(mesh, m, nullptr, true, true, 0)->noisy_vertices, 0);
  EXPECT_EQ(FindLocalNoise(mesh, m, nullptr, true, true, upper)->noisy_vertices,
            0);
  // Under theta_u only: a crease of 5 degrees' theta_u is no shallow one.
  EXPECT_GT(FindLocalNoise(mesh, m, nullptr, true, true, 5 * kRadPerDeg)
                ->noisy_vertices,
            0);
  const TriMesh cube = ToTriMesh(CubeNoisyAbove(-1));
  const MeshMeasures c = ComputeMeasures(cube, {}).value();
  const int64_t without =
      FindLocalNoise(cube, c, nullptr, true, true, 0)->noisy_vertices;
  EXPECT_GT(without, 0);
  EXPECT_EQ(FindLocalNoise(cube, c, nullptr, true, true, upper)->noisy_vertices,
            without);
}

TEST(LocalNoiseTest, ChamferLinesInNoiseAreNoisy) {
  const Fixture f = WithNormalNoise(ChamferedBox(25, 12), 0.05, 7);
  const absl::StatusOr<IntakeMesh> intake = BuildIntakeMesh(f.mesh);
  ASSERT_TRUE(intake.ok());
  const TriMesh& mesh = intake->mesh;
  const LocalNoise noise = Find(mesh);
  int on_lines = 0, noisy = 0;
  for (auto v : mesh.vertices()) {
    bool on_line = false;
    for (auto u : v.vertices()) {
      on_line |= f.truth.edges.count(MakePair(intake->input_vertex[v.idx()],
                                              intake->input_vertex[u.idx()]));
    }
    if (!on_line) continue;
    ++on_lines;
    noisy += noise.noisy_vertex[v.idx()];
  }
  EXPECT_GT(on_lines, 100);
  EXPECT_EQ(noisy, on_lines);
}

// Whether a flat edge (below kLineFlatRad) lies within two edges of `v`.
bool HasFlatEdgeNear(const TriMesh& mesh, const MeshMeasures& m, size_t v) {
  for (auto u : mesh.vv_range(TriMesh::VertexHandle(v))) {
    for (auto w : mesh.vv_range(u)) {
      for (auto e : w.edges()) {
        if (m.face_angle[e.idx()] < kLineFlatRad) return true;
      }
    }
  }
  return false;
}

// 1-to-4 subdivision adds flat edges, which would dilute a vertex's
// neighbourhood; looking past the midpoints (line points) leaves every
// verdict as it was: the original vertices keep their flags and noise
// levels, and each midpoint is as noisy as the edge it splits.
TEST(LocalNoiseTest, SubdivisionChangesNoVerdict) {
  const MeshArrays coarse = CubeNoisyAbove(0.5);
  const SubdividedMesh fine = MidpointSubdivide(coarse);
  const TriMesh coarse_mesh = ToTriMesh(coarse), mesh = ToTriMesh(fine.mesh);
  const LocalNoise before = Find(coarse_mesh), after = Find(mesh);
  ASSERT_GT(before.noisy_vertices, 0);
  const MeshMeasures mc = ComputeMeasures(coarse_mesh, {}).value();
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  int compared = 0;
  for (size_t v = 0; v < coarse.positions.size(); ++v) {
    // A flat edge's midpoint is no line point, and a vertex reached across
    // it is not looked past: only vertices with every edge bent, and their
    // bent neighbours, see the same neighbourhood after the split.
    if (HasFlatEdgeNear(coarse_mesh, mc, v)) continue;
    ++compared;
    EXPECT_EQ(before.noisy_vertex[v], after.noisy_vertex[v]) << v;
    EXPECT_NEAR(LocalNoiseLevel(coarse_mesh, mc.face_angle, v),
                LocalNoiseLevel(mesh, m.face_angle, v), 1e-9)
        << v;
  }
  EXPECT_GT(compared, 100);
  int split_edges = 0;
  for (const auto& [edge, mid] : fine.midpoint) {
    const int e = EdgeBetween(coarse_mesh, edge.first, edge.second);
    // A flat edge's midpoint is no line point: only bent edges count.
    if (mc.face_angle[e] < kLineFlatRad ||
        HasFlatEdgeNear(coarse_mesh, mc, edge.first) ||
        HasFlatEdgeNear(coarse_mesh, mc, edge.second)) {
      continue;
    }
    ++split_edges;
    EXPECT_EQ(after.noisy_vertex[mid], before.noisy_edge[e]) << mid;
  }
  EXPECT_GT(split_edges, 100);
}

TEST(LocalNoiseTest, LocalMedianIsTheLowerMedianOfTheStar) {
  // A cube corner's star in CubeMesh(1) has 90-degree ridges and flat
  // diagonals.
  const TriMesh mesh = ToTriMesh(CubeMesh(1));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  for (auto v : mesh.vertices()) {
    int ridges = 0, flats = 0;
    for (auto e : v.edges()) {
      (m.face_angle[e.idx()] > 1 ? ridges : flats) += 1;
    }
    const double median = LocalMedianAngle(mesh, m.face_angle, v.idx());
    EXPECT_NEAR(median, flats >= ridges ? 0 : M_PI / 2, 1e-9) << v.idx();
  }
}

// One NoiseLevels asked about every vertex, in an order that reaches each
// vertex's neighbours first, answers as a fresh LocalNoiseLevel does: what
// it keeps of one vertex never stands in for another's.
TEST(LocalNoiseTest, KeptLevelsAreTheLevels) {
  const TriMesh mesh = ToTriMesh(CubeNoisyAbove(0.5));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  NoiseLevels levels(mesh, m.face_angle);
  int positive = 0;
  for (int v = static_cast<int>(mesh.n_vertices()) - 1; v >= 0; --v) {
    const double level = levels.Level(v);
    EXPECT_EQ(level, LocalNoiseLevel(mesh, m.face_angle, v)) << v;
    EXPECT_EQ(level, levels.Level(v)) << v;
    positive += level > 0;
  }
  EXPECT_GT(positive, 10);
}

TEST(LocalNoiseTest, StopsWhenAsked) {
  const TriMesh mesh = ToTriMesh(CubeMesh(2));
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  StopToken stop;
  stop.RequestStop();
  EXPECT_EQ(FindLocalNoise(mesh, m, &stop).status().code(),
            absl::StatusCode::kCancelled);
}

}  // namespace
}  // namespace ridgeline
