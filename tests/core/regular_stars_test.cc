// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/regular_stars.h"

#include "core/local_noise.h"
#include "core/measures.h"
#include "core/straight_lines.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

struct Judged {
  int vertices = 0;  // No line points.
  int regular = 0;
  int64_t noisy = 0, noisy_irregular = 0;  // FindLocalNoise without the rule.
};

Judged Judge(const MeshArrays& arrays) {
  const TriMesh mesh = ToTriMesh(arrays);
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  const StraightLines lines = FindStraightLines(mesh, m.face_angle);
  Judged j;
  for (auto v : mesh.vertices()) {
    if (lines.line_point[v.idx()]) continue;
    ++j.vertices;
    j.regular += IsRegularStar(mesh, m, lines, v.idx());
  }
  j.noisy = FindLocalNoise(mesh, m, nullptr, true, true).value().noisy_vertices;
  j.noisy_irregular =
      FindLocalNoise(mesh, m, nullptr, true, false).value().noisy_vertices;
  return j;
}

// A closed solid of revolution: `profile` (r, z) from the axis round to the
// axis, `around` chords, each quad cut by the same diagonal.
MeshArrays Revolved(const std::vector<std::array<double, 2>>& profile,
                    int around) {
  MeshArrays m;
  const int n = static_cast<int>(profile.size());
  std::vector<std::vector<uint32_t>> ring(n);
  for (int i = 0; i < n; ++i) {
    const int copies = profile[i][0] == 0 ? 1 : around;
    for (int k = 0; k < copies; ++k) {
      const double t = 2 * M_PI * k / around;
      ring[i].push_back(static_cast<uint32_t>(m.positions.size()));
      m.positions.push_back({profile[i][0] * std::cos(t),
                             profile[i][0] * std::sin(t), profile[i][1]});
    }
  }
  auto at = [&](int i, int k) {
    return ring[i][ring[i].size() == 1 ? 0 : k % around];
  };
  for (int i = 0; i + 1 < n; ++i) {
    for (int k = 0; k < around; ++k) {
      const uint32_t a = at(i, k), b = at(i, k + 1), c = at(i + 1, k + 1),
                     d = at(i + 1, k);
      if (a != b) m.triangles.push_back({a, b, c});
      if (c != d) m.triangles.push_back({a, c, d});
    }
  }
  return m;
}

// A flange on a hub, its root a concave r0.6 round in six chords between
// the hub's wall and the flange's top: a torus's saddle between a plane and
// a cylinder, cut into 20 chords round. Its diagonals bend against its
// rings, and over two rings it is no quadric: without the rule its
// vertices read noisy; every star repeats round the axis.
MeshArrays FlangeRoot() {
  constexpr int kChords = 6;
  std::vector<std::array<double, 2>> p = {{0, 0}, {14, 0}, {14, 8}};
  for (int k = 0; k <= kChords; ++k) {
    const double t = M_PI / 2 * k / kChords;
    p.push_back({9.6 - 0.6 * std::sin(t), 8.6 - 0.6 * std::cos(t)});
  }
  p.push_back({9, 20});
  p.push_back({0, 20});
  return Revolved(p, 20);
}

TEST(RegularStarsTest, CoarseFlangeRootIsNoNoise) {
  const Judged j = Judge(FlangeRoot());
  EXPECT_GT(j.noisy_irregular, j.vertices / 2);
  EXPECT_EQ(j.noisy, 0);
  // The two poles' fans have no neighbour of their kind.
  EXPECT_EQ(j.regular, j.vertices - 2);
}

// A coarse torus is a ring of equal stars turned about its axis, and its
// inner half is a saddle whose diagonals bend against the rings: clean,
// it balances as noise does. Every star repeats along its ring.
TEST(RegularStarsTest, CoarseTorusStarsRepeat) {
  const Judged j = Judge(Torus(12).mesh);
  EXPECT_EQ(j.regular, j.vertices);
  EXPECT_EQ(j.noisy, 0);
}

// Noise of 1% of the edges moves the vertices apart: almost no star
// repeats, and the noise is found as without the rule. The suite's noise
// moves each vertex by the same fraction in or out, so where a vertex and
// its neighbours all moved alike its star is the clean one offset, and
// may repeat (2 of 512 vertices on two of these seeds).
TEST(RegularStarsTest, NoisyStarsDoNotRepeat) {
  for (int seed = 1; seed <= 4; ++seed) {
    Fixture root;
    root.mesh = FlangeRoot();
    for (const MeshArrays& mesh : {WithNormalNoise(Torus(32), 0.01, seed).mesh,
                                   WithNormalNoise(root, 0.01, seed).mesh}) {
      const Judged j = Judge(mesh);
      EXPECT_LE(j.regular, j.vertices / 100) << seed;
      EXPECT_EQ(j.noisy, j.noisy_irregular) << seed;
      EXPECT_GT(j.noisy, j.vertices / 2) << seed;
    }
  }
}

// A 1-to-4 split keeps every bent edge's fold on its halves and adds flat
// edges: the round's stars, read past line points, repeat as before.
TEST(RegularStarsTest, SplitStarsRepeatAsWhole) {
  const Judged whole = Judge(FlangeRoot());
  const Judged split = Judge(MidpointSubdivide(FlangeRoot()).mesh);
  EXPECT_EQ(split.regular, whole.regular);
  EXPECT_EQ(split.noisy, 0);
}

}  // namespace
}  // namespace ridgeline
