// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/turning_sides.h"

#include <set>
#include <string>

#include "core/detect.h"
#include "gtest/gtest.h"
#include "tests/fixtures/accuracy_suite.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/invariance_measures.h"

namespace ridgeline {
namespace {

// The accuracy suite's CAD fixture `name` and its index in the suite (the
// noisy family gives case i noise seed s + i).
Fixture CadFixture(const std::string& name, int* index) {
  int i = 0;
  for (Fixture& f : CadFixtures()) {
    if (f.name == name) {
      *index = i;
      return f;
    }
    ++i;
  }
  ADD_FAILURE() << "no " << name << " fixture";
  return {};
}

std::set<VertexPair> Detect(const Fixture& f, bool rule) {
  DetectOptions options;
  options.rules.turning_sides = rule;
  const auto edges = DetectedEdges(f.mesh, options);
  EXPECT_TRUE(edges.ok()) << edges.status();
  return edges.ok() ? *edges : std::set<VertexPair>();
}

int FalseOf(const Fixture& f, const std::set<VertexPair>& edges) {
  int n = 0;
  for (const VertexPair& e : edges) n += f.truth.edges.count(e) ? 0 : 1;
  return n;
}

// The noisy family's cylinder_48 at noise seed 1 (5% of the edges): one
// facet line reads a line average of 14 degrees with 3.6 beside it, stands
// out as crisp and is found rim to rim, 12 false edges. Its surface turns
// on through the next lines on both sides, so with the rule it is no seed;
// the rims (the truth) are kept.
TEST(TurningSidesTest, NoisyCylinderFacetLineIsNoCrease) {
  int index = 0;
  const Fixture clean = CadFixture("cylinder_48", &index);
  const Fixture noisy = WithNormalNoise(clean, 0.05, 1 + index);
  const std::set<VertexPair> off = Detect(noisy, false);
  const std::set<VertexPair> on = Detect(noisy, true);
  EXPECT_GE(FalseOf(noisy, off), 12);
  EXPECT_EQ(FalseOf(noisy, on), 0);
  EXPECT_EQ(on.size(), off.size() - FalseOf(noisy, off));
}

// Creases between flats keep their seeds: the noisy chamfer boxes (their
// rings' lines have flats beside them) come out the same edge for edge at
// the default seed, and clean ground never asks the rule.
TEST(TurningSidesTest, NoisyChamfersAndCleanGroundUnchanged) {
  for (const char* name : {"chamfer18_n8", "chamfer25_n12", "cube_n9"}) {
    int index = 0;
    const Fixture clean = CadFixture(name, &index);
    EXPECT_EQ(Detect(clean, true), Detect(clean, false)) << name;
    const Fixture noisy =
        WithNormalNoise(clean, 0.05, kDefaultNoiseSeed + index);
    EXPECT_EQ(Detect(noisy, true), Detect(noisy, false)) << name;
  }
}

}  // namespace
}  // namespace ridgeline
