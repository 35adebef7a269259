#include "core/radix_select.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "gtest/gtest.h"

namespace ridgeline {
namespace {

// The value nth_element puts at k, on spreads the counting narrows in
// different ways: uniform, few distinct values, a huge range of exponents,
// values a rounding apart, and sizes either side of the few left to sort.
TEST(RadixSelectTest, SameAsNthElement) {
  std::mt19937_64 random(3);
  for (int trial = 0; trial < 80; ++trial) {
    const size_t n = 1 + random() % (trial % 2 ? 3000 : 60000);
    std::vector<double> values(n);
    for (double& x : values) {
      switch (trial % 4) {
        case 0:
          x = std::uniform_real_distribution<double>(0, 5)(random);
          break;
        case 1:
          x = static_cast<double>(random() % 7) * 0.25;
          break;
        case 2:
          x = std::exp(std::normal_distribution<double>(0, 20)(random));
          break;
        default:
          x = 1.0 + static_cast<double>(random() % 3) * 1e-15;
      }
    }
    if (trial % 5 == 0) values[0] = 0.0;
    const size_t k = random() % n;
    std::vector<double> sorted = values;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k),
                     sorted.end());
    EXPECT_EQ(NthSmallestNonNegative(values, k), sorted[k])
        << "trial " << trial << " n " << n << " k " << k;
  }
}

}  // namespace
}  // namespace ridgeline
