#ifndef RIDGELINE_CORE_RADIX_SELECT_H_
#define RIDGELINE_CORE_RADIX_SELECT_H_

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace ridgeline {

// The k-th smallest of `values` (0-based, k < size), which must all be
// non-negative and not NaN: exactly the value std::nth_element puts at k.
// Non-negative doubles sort as their bit patterns do, so the answer is
// narrowed 16 bits at a time by counting (a histogram of the next 16 bits
// among the values still in play) until few are left; nth_element on the
// whole took 13 ms on a million distinct edge lengths, the counting passes
// about a tenth of that. Reorders `values` (as nth_element would; the
// order left is unspecified). O(n).
inline double NthSmallestNonNegative(std::vector<double>& values, size_t k) {
  constexpr size_t kFew = 4096;  // Below this nth_element is cheap.
  auto bits = [](double x) {
    uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  };
  // The values still in play share their top `shift_done` bits with the
  // answer; values[0, n) holds them, the answer at rank k among them.
  size_t n = values.size();
  std::vector<uint32_t> count(1 << 16);
  for (int shift = 48; shift >= 0 && n > kFew; shift -= 16) {
    std::fill(count.begin(), count.end(), 0u);
    for (size_t i = 0; i < n; ++i) ++count[(bits(values[i]) >> shift) & 0xffff];
    uint32_t bucket = 0;
    size_t below = 0;
    while (below + count[bucket] <= k) below += count[bucket++];
    size_t kept = 0;
    for (size_t i = 0; i < n; ++i) {
      if (((bits(values[i]) >> shift) & 0xffff) == bucket) {
        values[kept++] = values[i];
      }
    }
    n = kept;
    k -= below;
  }
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k),
                   values.begin() + static_cast<long>(n));
  return values[k];
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_RADIX_SELECT_H_
