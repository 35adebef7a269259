// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/ring_folds.h"

#include <string>

#include "core/angles.h"
#include "core/detect.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/accuracy_suite.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr double kUpper = 40 * kRadPerDeg;

Fixture Chamfer18() {
  for (Fixture& f : CadFixtures()) {
    if (f.name == "chamfer18_n8") return f;
  }
  ADD_FAILURE() << "no chamfer18_n8 fixture";
  return {};
}

// The accuracy suite's noisy chamfer18_n8 (its fifth CAD fixture, seeded
// kDefaultNoiseSeed + 4, 5% of the edges): the noise sank the back side's
// crease vertices, and the side's edges read 1.4-18 degrees.
Fixture NoisyChamfer18() {
  return WithNormalNoise(Chamfer18(), 0.05, kDefaultNoiseSeed + 4);
}

struct Found {
  int truth = 0, falses = 0;
};

Found Detect(const Fixture& f, bool rule) {
  DetectOptions options;
  options.rules.ring_folds = rule;
  const auto result = DetectFeatures(f.mesh, options);
  EXPECT_TRUE(result.ok()) << result.status();
  Found found;
  for (const FeatureEdge& e : result->edges) {
    if (f.truth.edges.count(MakePair(e.v0, e.v1))) {
      ++found.truth;
    } else {
      ++found.falses;
    }
  }
  return found;
}

// With the rule the back side and its mitres come back: six more of the
// chamfer's edges (15 lost without it, 9 with), no false edge.
TEST(RingFoldsTest, NoisyChamferSideIsFound) {
  const Fixture noisy = NoisyChamfer18();
  const Found off = Detect(noisy, false), on = Detect(noisy, true);
  EXPECT_GE(on.truth, off.truth + 6);
  EXPECT_EQ(on.falses, off.falses);
}

// The clean chamfer's creases fold as the noisy one's and one side is flat
// beyond them, but every vertex lies on its plane: the ground is no noise,
// and nothing is raised even where every other test would pass.
TEST(RingFoldsTest, CleanGroundIsNotRaised) {
  const Fixture clean = Chamfer18();
  const TriMesh mesh = ToTriMesh(clean.mesh);
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  std::vector<uint8_t> noisy(mesh.n_edges(), 1);
  std::vector<int8_t> convexity(mesh.n_edges(), 0);
  std::vector<double> crease(mesh.n_edges(), 0);
  int folding = 0;
  for (auto e : mesh.edges()) {
    const int i = e.idx();
    convexity[i] = static_cast<int8_t>(EdgeConvexity(mesh, m, i));
    // Every shallow crease as if its line averaged 10 degrees.
    crease[i] = m.face_angle[i] < kUpper && m.face_angle[i] > DegToRad(5)
                    ? DegToRad(10)
                    : m.face_angle[i];
    if (crease[i] != DegToRad(10)) continue;
    const RingFoldReading r = ReadRingFold(mesh, m, kUpper, i);
    if (std::fabs(r.fold) >= DegToRad(kRingFoldMinDeg) &&
        r.flat <= DegToRad(kRingFoldFlatDeg)) {
      ++folding;
      EXPECT_LT(r.residual, kRingFoldMinResidual);
    }
  }
  EXPECT_GT(folding, 20);
  const std::vector<double> before = crease;
  EXPECT_TRUE(
      RaiseByRingFolds(mesh, m, kUpper, noisy, convexity, crease).empty());
  EXPECT_EQ(crease, before);
}

// On the noisy chamfer the raised edges are the chamfer's, read about its
// 18 degrees, on ground whose stars miss their surfaces by the noise.
TEST(RingFoldsTest, RaisedEdgesAreTheChamfers) {
  const Fixture f = NoisyChamfer18();
  const TriMesh mesh = ToTriMesh(f.mesh);
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  int raised_truth = 0;
  for (auto e : mesh.edges()) {
    const int i = e.idx();
    const auto h = mesh.halfedge_handle(e, 0);
    const bool truth =
        f.truth.edges.count(MakePair(mesh.from_vertex_handle(h).idx(),
                                     mesh.to_vertex_handle(h).idx())) > 0;
    if (!truth || m.face_angle[i] >= kUpper) continue;
    const RingFoldReading r = ReadRingFold(mesh, m, kUpper, i);
    if (std::fabs(r.fold) < DegToRad(kRingFoldMinDeg) ||
        r.flat > DegToRad(kRingFoldFlatDeg)) {
      continue;
    }
    ++raised_truth;
    EXPECT_LT(std::fabs(r.fold), DegToRad(30));
    EXPECT_GE(r.residual, kRingFoldMinResidual);
  }
  EXPECT_GT(raised_truth, 20);
}

TEST(RingFoldsTest, PieceOfRaisedEdges) {
  const std::vector<uint8_t> raised = {1, 1, 0, 0};
  const std::vector<double> crease = {0.3, 0.3, DegToRad(15), DegToRad(10)};
  EXPECT_TRUE(RingFoldedPiece({0, 1, 2}, raised, crease));
  EXPECT_TRUE(RingFoldedPiece({0, 2}, raised, crease));
  EXPECT_FALSE(RingFoldedPiece({0, 2, 3}, raised, crease));  // 3 is weak.
  EXPECT_FALSE(RingFoldedPiece({2}, raised, crease));        // None raised.
}

}  // namespace
}  // namespace ridgeline
