// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/strip_lines.h"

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

// The accuracy suite's fixture `name` among `all` and its index there (the
// noisy family gives case i noise seed s + i).
Fixture FixtureOf(const std::vector<Fixture>& all, const std::string& name,
                  int* index) {
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i].name == name) {
      *index = static_cast<int>(i);
      return all[i];
    }
  }
  ADD_FAILURE() << "no " << name << " fixture";
  return {};
}

std::set<VertexPair> Detect(const Fixture& f, bool rule) {
  DetectOptions options;
  options.rules.strip_lines = rule;
  const auto edges = DetectedEdges(f.mesh, options);
  EXPECT_TRUE(edges.ok()) << edges.status();
  return edges.ok() ? *edges : std::set<VertexPair>();
}

int TrueOf(const Fixture& f, const std::set<VertexPair>& edges) {
  int n = 0;
  for (const VertexPair& e : edges) n += f.truth.edges.count(e) ? 1 : 0;
  return n;
}

// The noisy family's 10-degree chamfer ring (5% noise, default seed): no
// edge of it stands out, and without the rule all 40 are lost. One side's
// eight edges fold 15 degrees as a line, against a strip spread of 2.4,
// between flat sides: with the rule that side is found, and nothing false.
TEST(StripLinesTest, NoisyShallowChamferSideFoundAsALine) {
  int index = 0;
  const Fixture clean = FixtureOf(CadFixtures(), "chamfer10_n8", &index);
  const Fixture noisy = WithNormalNoise(clean, 0.05, kDefaultNoiseSeed + index);
  const std::set<VertexPair> off = Detect(noisy, false);
  const std::set<VertexPair> on = Detect(noisy, true);
  EXPECT_EQ(TrueOf(noisy, off), static_cast<int>(off.size()));
  EXPECT_EQ(TrueOf(noisy, on), static_cast<int>(on.size()));
  EXPECT_GE(TrueOf(noisy, on), TrueOf(noisy, off) + 8);
}

// Clean ground never asks the rule, and a noisy sphere's meridians (each
// vertex turning by less than a straight walk allows, and sides that turn
// on) are no strip lines.
TEST(StripLinesTest, CleanGroundAndNoisySphereUnchanged) {
  for (const char* name : {"chamfer10_n8", "chamfer18_n8", "cylinder_48"}) {
    int index = 0;
    const Fixture clean = FixtureOf(CadFixtures(), name, &index);
    EXPECT_EQ(Detect(clean, true), Detect(clean, false)) << name;
  }
  int index = 0;
  const Fixture sphere = FixtureOf(SmoothFixtures(), "sphere_64", &index);
  const Fixture noisy = WithNormalNoise(sphere, 0.05, kDefaultNoiseSeed);
  EXPECT_EQ(Detect(noisy, true), Detect(noisy, false));
}

}  // namespace
}  // namespace ridgeline
