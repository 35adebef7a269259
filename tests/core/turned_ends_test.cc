// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/turned_ends.h"

#include <set>
#include <string>

#include "core/detect.h"
#include "core/noisy_growing.h"
#include "gtest/gtest.h"
#include "tests/fixtures/accuracy_suite.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/invariance_measures.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

Fixture CadFixture(const std::string& name) {
  for (Fixture& f : CadFixtures()) {
    if (f.name == name) return f;
  }
  ADD_FAILURE() << "no " << name << " fixture";
  return {};
}

std::set<VertexPair> Detect(const Fixture& f, bool rule) {
  DetectOptions options;
  options.rules.turned_ends = rule;
  // Strip lines read the ring's noisy sides whole whether turned ends run
  // or not: this test is turned ends' alone.
  options.rules.strip_lines = false;
  const auto edges = DetectedEdges(f.mesh, options);
  EXPECT_TRUE(edges.ok()) << edges.status();
  return edges.ok() ? *edges : std::set<VertexPair>();
}

int TruthOf(const Fixture& f, const std::set<VertexPair>& edges) {
  int n = 0;
  for (const VertexPair& e : edges) n += f.truth.edges.count(e) ? 1 : 0;
  return n;
}

// The accuracy suite's noisy chamfer18_n8 at noise seed 4 (its fifth CAD
// fixture: seed 4 + 4, 5% of the edges). Noise lost the four mitres, two
// curves end at each of the ring's corners, and every 7-8 edge side was
// short-false: the whole ring (40 edges) was lost. With the rule the four
// corners are turned ends and the sides (31 of their 32 edges) come back,
// with no false edge.
TEST(TurnedEndsTest, NoisyChamferRingIsFound) {
  const Fixture noisy = WithNormalNoise(CadFixture("chamfer18_n8"), 0.05, 8);
  const std::set<VertexPair> off = Detect(noisy, false);
  const std::set<VertexPair> on = Detect(noisy, true);
  EXPECT_GE(TruthOf(noisy, on), TruthOf(noisy, off) + 30);
  EXPECT_EQ(on.size() - TruthOf(noisy, on), off.size() - TruthOf(noisy, off));
}

// Clean ground takes no turned end: the clean chamfer boxes, whose mitres
// are found, and every smooth control with noise (whose soft folds grow as
// long pieces too) come out the same edge for edge.
TEST(TurnedEndsTest, CleanAndSmoothUnchanged) {
  for (const char* name : {"chamfer10_n8", "chamfer18_n8", "chamfer25_n12"}) {
    const Fixture clean = CadFixture(name);
    EXPECT_EQ(Detect(clean, true), Detect(clean, false)) << name;
  }
  uint64_t seed = kDefaultNoiseSeed;
  for (const Fixture& f : SmoothFixtures()) {
    const Fixture noisy = WithNormalNoise(f, 0.05, seed++);
    EXPECT_EQ(Detect(noisy, true), Detect(noisy, false)) << noisy.name;
  }
}

// A piece of `edges` edges from the vertex at `from` along `dir`, on the
// grid lines of a clean cube's top.
Subcurve Walk(const TriMesh& mesh, OpenMesh::Vec3d from,
              const OpenMesh::Vec3d& dir, int edges) {
  Subcurve s;
  TriMesh::VertexHandle v;
  for (auto u : mesh.vertices()) {
    if ((mesh.point(u) - from).norm() < 1e-9) v = u;
  }
  EXPECT_TRUE(v.is_valid());
  if (!v.is_valid()) return s;
  s.vertices.push_back(v.idx());
  for (int k = 0; k < edges; ++k) {
    TriMesh::HalfedgeHandle next;
    for (auto h : mesh.voh_range(v)) {
      const auto d =
          (mesh.point(mesh.to_vertex_handle(h)) - mesh.point(v)).normalized();
      if (OpenMesh::dot(d, dir) > 0.999) next = h;
    }
    EXPECT_TRUE(next.is_valid());
    if (!next.is_valid()) return s;
    s.edges.push_back(mesh.edge_handle(next).idx());
    v = mesh.to_vertex_handle(next);
    s.vertices.push_back(v.idx());
  }
  return s;
}

// Two long pieces with a crisp edge each, meeting at a right angle where
// two curves end on noisy ground, make a turned end; not so when they go on
// straight (a crease cut in its middle is the gap step's), when one has no
// crisp edge, when one curve ends there, or on clean ground (unless clean
// turned ends are asked).
TEST(TurnedEndsTest, OnlyTurningCrispPiecesMeet) {
  const TriMesh mesh = ToTriMesh(Cube(8).mesh);
  const OpenMesh::Vec3d centre(0, 0, 1);
  const Subcurve x = Walk(mesh, centre, {1, 0, 0}, 4);
  const Subcurve y = Walk(mesh, centre, {0, 1, 0}, 4);
  const Subcurve back = Walk(mesh, centre, {-1, 0, 0}, 4);
  ASSERT_EQ(x.edges.size(), 4u);
  ASSERT_EQ(y.edges.size(), 4u);
  ASSERT_EQ(back.edges.size(), 4u);
  const int v = x.vertices.front();
  std::vector<double> crease(mesh.n_edges(), 0);
  std::vector<uint8_t> noisy(mesh.n_vertices(), 1), clean(mesh.n_vertices());
  const GrowingThresholds on_noise(mesh, crease, UrlThresholds{}, &noisy);
  const GrowingThresholds on_clean(mesh, crease, UrlThresholds{}, &clean);
  std::vector<uint8_t> ends(mesh.n_vertices(), 0);
  ends[v] = 2;
  std::vector<uint8_t> crisp(mesh.n_edges(), 0);
  crisp[x.edges[2]] = crisp[y.edges[1]] = crisp[back.edges[3]] = 1;
  const auto turned = [&](const std::vector<Subcurve>& pieces,
                          const GrowingThresholds& g, int length,
                          bool clean = false) {
    const std::vector<uint8_t> t =
        FindTurnedEnds(mesh, pieces, ends, g, length, crisp, clean);
    return !t.empty() && t[v] != 0;
  };
  EXPECT_TRUE(turned({x, y}, on_noise, 4));
  EXPECT_FALSE(turned({x, y}, on_noise, 5));  // Shorter than asked.
  EXPECT_FALSE(turned({x, back}, on_noise, 4));
  EXPECT_FALSE(turned({x, y}, on_clean, 4));
  // Clean turned ends: on clean ground too, by the same tests.
  EXPECT_TRUE(turned({x, y}, on_clean, 4, true));
  EXPECT_FALSE(turned({x, back}, on_clean, 4, true));
  EXPECT_FALSE(turned({x, y}, on_clean, 5, true));
  EXPECT_FALSE(turned({x, y, back}, on_noise, 4));  // Three: no pair.
  ends[v] = 1;
  EXPECT_FALSE(turned({x, y}, on_noise, 4));
  ends[v] = 2;
  crisp[y.edges[1]] = 0;
  EXPECT_FALSE(turned({x, y}, on_noise, 4));
}

}  // namespace
}  // namespace ridgeline
