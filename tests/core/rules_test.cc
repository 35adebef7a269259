// Every one of Ridgeline's rules (DetectOptions::Rules) is live: on the
// accuracy suite's meshes, turning it alone off changes some case's
// features. A rule that changes nothing anywhere is dead code or a switch
// that is not wired (what each rule buys: ridgeline-accuracy --rule_off).

#include <string>
#include <vector>

#include "core/detect.h"
#include "gtest/gtest.h"
#include "tests/fixtures/accuracy_suite.h"

namespace ridgeline {
namespace {

bool SameFeatures(const DetectionResult& a, const DetectionResult& b) {
  if (a.edges.size() != b.edges.size() ||
      a.corners.size() != b.corners.size() ||
      a.curves.size() != b.curves.size()) {
    return false;
  }
  for (size_t i = 0; i < a.edges.size(); ++i) {
    if (a.edges[i].v0 != b.edges[i].v0 || a.edges[i].v1 != b.edges[i].v1) {
      return false;
    }
  }
  for (size_t i = 0; i < a.corners.size(); ++i) {
    if (a.corners[i].vertex != b.corners[i].vertex ||
        a.corners[i].kind != b.corners[i].kind) {
      return false;
    }
  }
  return true;
}

TEST(RulesTest, EveryRuleOffChangesSomeCase) {
  auto suite = BuildAccuracySuite(RIDGELINE_TEST_DATA_DIR);
  ASSERT_TRUE(suite.ok()) << suite.status();
  std::vector<const DetectOptions::NamedRule*> untested;
  for (const auto& r : DetectOptions::RuleFields()) untested.push_back(&r);
  // Case by case, so that the test stops as soon as every rule has shown
  // that it matters.
  for (const AccuracyCase& c : *suite) {
    if (untested.empty()) break;
    const auto defaults = DetectFeatures(c.mesh, DetectOptions{});
    ASSERT_TRUE(defaults.ok()) << c.name;
    std::vector<const DetectOptions::NamedRule*> still;
    for (const DetectOptions::NamedRule* r : untested) {
      DetectOptions options;
      options.rules.*r->field = false;
      const auto off = DetectFeatures(c.mesh, options);
      ASSERT_TRUE(off.ok()) << c.name;
      if (SameFeatures(*defaults, *off)) still.push_back(r);
    }
    untested = still;
  }
  for (const DetectOptions::NamedRule* r : untested) {
    ADD_FAILURE() << r->name << " changes no case of the suite";
  }
}

}  // namespace
}  // namespace ridgeline
