#include "core/disjoint_sets.h"

#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;

TEST(DisjointSetsTest, EachIdStartsAlone) {
  DisjointSets sets(3);
  EXPECT_EQ(sets.Find(0), 0u);
  EXPECT_EQ(sets.Find(2), 2u);
}

// The smallest id of a set is its root whatever the order of the unions:
// what makes intake's numbering independent of the order it joins fans.
TEST(DisjointSetsTest, TheSmallestIdIsTheRootInAnyUnionOrder) {
  DisjointSets forward(6), backward(6);
  forward.Union(4, 5);
  forward.Union(1, 4);
  forward.Union(2, 3);
  backward.Union(3, 2);
  backward.Union(4, 1);
  backward.Union(5, 4);
  const std::vector<uint32_t> a = std::move(forward).Flatten();
  const std::vector<uint32_t> b = std::move(backward).Flatten();
  EXPECT_THAT(a, ElementsAre(0, 1, 2, 2, 1, 1));
  EXPECT_EQ(a, b);
}

TEST(DisjointSetsTest, UnionWithinOneSetChangesNothing) {
  DisjointSets sets(4);
  sets.Union(0, 1);
  sets.Union(1, 0);
  sets.Union(1, 1);
  EXPECT_THAT(std::move(sets).Flatten(), ElementsAre(0, 0, 2, 3));
}

}  // namespace
}  // namespace ridgeline
