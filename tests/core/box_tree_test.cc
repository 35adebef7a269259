#include "core/box_tree.h"

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "gtest/gtest.h"

namespace ridgeline {
namespace {

using Vec = std::array<double, 3>;

double Euclid(const Vec& a, const Vec& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

// Against brute force over random segments: the nearest item (ties to the
// smaller index) and the exact set of boxes meeting a query box.
TEST(BoxTreeTest, AgreesWithBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec> points(500);
  for (Vec& p : points) p = {u(rng), u(rng), u(rng)};
  // Duplicates make ties.
  for (int i = 0; i < 20; ++i) points.push_back(points[i * 3]);
  std::vector<Box3> boxes;
  for (const Vec& p : points) boxes.push_back(Box3::Point(p));
  const BoxTree tree(boxes);
  ASSERT_EQ(tree.size(), static_cast<int>(points.size()));
  for (int q = 0; q < 200; ++q) {
    const Vec p = q < 20 ? points[q * 3] : Vec{u(rng), u(rng), u(rng)};
    int best = -1;
    double best_d = INFINITY;
    for (size_t i = 0; i < points.size(); ++i) {
      const double d = Euclid(p, points[i]);
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(i);
      }
    }
    const auto hit =
        tree.Nearest(p, [&](int i) { return Euclid(p, points[i]); });
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->item, best);
    EXPECT_EQ(hit->distance, best_d);

    const Box3 query = Box3::Around(p, 0.2);
    std::set<int> expected, got;
    for (size_t i = 0; i < points.size(); ++i) {
      bool in = true;
      for (int k = 0; k < 3; ++k) {
        in = in && std::fabs(points[i][k] - p[k]) <= 0.2;
      }
      if (in) expected.insert(static_cast<int>(i));
    }
    tree.ForEachOverlapping(query, [&](int i) { got.insert(i); });
    EXPECT_EQ(got, expected);
  }
}

TEST(BoxTreeTest, EmptyTreeAndExcludedItems) {
  const BoxTree empty({});
  EXPECT_FALSE(empty.Nearest({0, 0, 0}, [](int) { return 0.0; }).has_value());
  const BoxTree two({Box3::Point({0, 0, 0}), Box3::Point({1, 0, 0})});
  // Item 0 excluded by an infinite distance: the other one is found.
  const auto hit =
      two.Nearest({0, 0, 0}, [](int i) { return i == 0 ? INFINITY : 1.0; });
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->item, 1);
}

TEST(BoxTreeTest, SegmentBoxes) {
  const Box3 b = Box3::Segment({1, -2, 3}, {-1, 2, 3});
  EXPECT_EQ(b.lo, (Vec{-1, -2, 3}));
  EXPECT_EQ(b.hi, (Vec{1, 2, 3}));
  EXPECT_EQ(DistanceToBox({0, 0, 5}, b), 2);
  EXPECT_EQ(DistanceToBox({0, 0, 3}, b), 0);
}

}  // namespace
}  // namespace ridgeline
