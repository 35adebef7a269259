// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/star_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/local_noise.h"
#include "core/measures.h"
#include "core/straight_lines.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// A deterministic offset in [-1, 1] for (i, k).
double Jitter(uint64_t i, int k) {
  uint64_t x = (i + 1) * 0x9E3779B97F4A7C15ull +
               static_cast<uint64_t>(k) * 0xBF58476D1CE4E5B9ull;
  x ^= x >> 31;
  x *= 0x94D049BB133111EBull;
  x ^= x >> 29;
  return static_cast<double>(x % 2001) / 1000.0 - 1.0;
}

// An open tube of radius 1 cut as an unstructured mesher cuts a coarse
// cylinder: `around` columns, rows 0.25 apart, every inner vertex moved
// along and around the surface by up to a third of a cell (it stays on the
// cylinder), each quad cut by a diagonal chosen at random. The diagonals
// bend both ways by several degrees, as on a MeshAdapt export.
MeshArrays SkewedTube(int around, int rows) {
  MeshArrays m;
  const double dz = 0.25;
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i < around; ++i) {
      const uint64_t id = static_cast<uint64_t>(j * around + i);
      const bool inner = j > 0 && j < rows;
      const double t =
          2 * M_PI * (i + (inner ? Jitter(id, 0) / 3 : 0.0)) / around;
      const double z = dz * (j + (inner ? Jitter(id, 1) / 3 : 0.0));
      m.positions.push_back({std::cos(t), std::sin(t), z});
    }
  }
  auto at = [&](int i, int j) {
    return static_cast<uint32_t>(j * around + (i % around));
  };
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < around; ++i) {
      const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1),
                     d = at(i, j + 1);
      if (Jitter(a, 2) > 0) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      } else {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      }
    }
  }
  return m;
}

// The residuals of every vertex that has one, sorted.
std::vector<double> Residuals(const TriMesh& mesh) {
  std::vector<double> out;
  for (auto v : mesh.vertices()) {
    const double r = StarFitResidual(mesh, v.idx());
    if (r != kNoFit) out.push_back(r);
  }
  std::sort(out.begin(), out.end());
  return out;
}

Fixture AsFixture(const MeshArrays& mesh) {
  Fixture f;
  f.mesh = mesh;
  return f;
}

TEST(StarFitTest, CleanSkewedTubeFitsAndNoiseDoesNot) {
  const MeshArrays clean = SkewedTube(24, 12);
  const std::vector<double> fit = Residuals(ToTriMesh(clean));
  ASSERT_GT(fit.size(), 200u);
  EXPECT_LT(fit.back(), kNoiseFitMinResidual);
  // Noise of 2% of the edges moves most stars well off any quadric.
  const std::vector<double> noisy =
      Residuals(ToTriMesh(WithNormalNoise(AsFixture(clean), 0.02, 3).mesh));
  ASSERT_EQ(noisy.size(), fit.size());
  EXPECT_GT(noisy[noisy.size() / 4], kNoiseFitMinResidual);
}

TEST(StarFitTest, CreasesAndBoundariesAreNoSmoothSurface) {
  const TriMesh cube = ToTriMesh(CubeMesh(8));
  int on_faces = 0, on_edges = 0;
  for (auto v : cube.vertices()) {
    const auto p = cube.point(v);
    int on_sides = 0, inside = 0;
    for (int k = 0; k < 3; ++k) {
      on_sides += p[k] == 0 || p[k] == 1;
      inside += p[k] >= 0.25 && p[k] <= 0.75;
    }
    // Two grid steps or more from the cube's edges, the star and its
    // neighbours' lie on one plane; on an edge (not a corner) they lie on
    // two planes meeting at 90 degrees.
    if (on_sides == 1 && inside == 2) {
      ++on_faces;
      EXPECT_LT(StarFitResidual(cube, v.idx()), 1e-9);
    } else if (on_sides == 2) {
      ++on_edges;
      EXPECT_GT(StarFitResidual(cube, v.idx()), kNoiseFitMinResidual);
    }
  }
  EXPECT_EQ(on_faces, 6 * 25);
  EXPECT_EQ(on_edges, 12 * 7);
  const TriMesh tube = ToTriMesh(SkewedTube(12, 4));
  EXPECT_EQ(StarFitResidual(tube, 0), kNoFit);  // On the open end.
}

// The noisy vertices of `mesh` three rows or more from the tube's ends, and
// how many vertices are so: a boundary vertex is fitted by no surface, so
// its own reading stands, and reaches two rows in.
std::pair<int, int> NoisyInside(const TriMesh& mesh, bool fitted) {
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const LocalNoise noise = FindLocalNoise(mesh, m, nullptr, fitted).value();
  int inside = 0, noisy = 0;
  for (auto v : mesh.vertices()) {
    const double z = mesh.point(v)[2];
    if (z < 0.75 || z > 2.25) continue;
    ++inside;
    noisy += noise.noisy_vertex[v.idx()];
  }
  return {noisy, inside};
}

// What the fit changes in local noise: the clean tube's diagonals balance
// (the scatter of face normals alone reads them as noise), its vertices lie
// on the cylinder; the same tube with 3% noise stays noisy.
TEST(StarFitTest, LocalNoiseTellsSkewedTubeFromNoise) {
  const MeshArrays clean = SkewedTube(24, 12);
  const auto [scatter, inside] = NoisyInside(ToTriMesh(clean), false);
  ASSERT_GT(inside, 100);
  EXPECT_GT(scatter, inside / 4);
  EXPECT_EQ(NoisyInside(ToTriMesh(clean), true).first, 0);
  const TriMesh noisy =
      ToTriMesh(WithNormalNoise(AsFixture(clean), 0.03, 5).mesh);
  EXPECT_GT(NoisyInside(noisy, true).first, inside / 2);
}

// A 1-to-4 split puts each bent edge's midpoint on its chord, off the
// cylinder: looking past those line points, the vertices of the whole mesh
// read almost as they did (a midpoint of an edge too flat to be a line's
// is taken as it is), and the split tube is as clean as the whole one.
TEST(StarFitTest, SubdivisionKeepsTheVerdicts) {
  const MeshArrays whole = SkewedTube(24, 12);
  const SubdividedMesh split = MidpointSubdivide(whole);
  const TriMesh a = ToTriMesh(whole), b = ToTriMesh(split.mesh);
  const MeshMeasures mb = ComputeMeasures(b, {}).value();
  const StraightLines lines = FindStraightLines(b, mb.face_angle);
  int compared = 0, same = 0, off_chords = 0;
  for (auto v : a.vertices()) {
    const double r = StarFitResidual(a, v.idx());
    if (r == kNoFit) continue;
    ++compared;
    ASSERT_FALSE(lines.line_point[v.idx()]);
    same += (StarFitResidual(b, v.idx(), &lines) <= kNoiseFitMinResidual) ==
            (r <= kNoiseFitMinResidual);
    off_chords += StarFitResidual(b, v.idx()) > kNoiseFitMinResidual;
  }
  ASSERT_GT(compared, 200);
  EXPECT_GE(same, 0.9 * compared);  // 250 of 264.
  EXPECT_GT(off_chords, compared / 2);
  EXPECT_EQ(NoisyInside(b, true).first, 0);
}

}  // namespace
}  // namespace ridgeline
