#ifndef RIDGELINE_CORE_DISJOINT_SETS_H_
#define RIDGELINE_CORE_DISJOINT_SETS_H_

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace ridgeline {

// Union-find over the ids 0..n-1 (intake: face corners, mesh vertices). The
// smaller root wins so that results do not depend on the order of unions; path
// halving keeps it near-linear.
class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), uint32_t{0});
  }
  uint32_t Find(uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void Union(uint32_t a, uint32_t b) {
    a = Find(a);
    b = Find(b);
    if (a < b) {
      parent_[b] = a;
    } else if (b < a) {
      parent_[a] = b;
    }
  }
  // Element -> its root, for every element; the sets are consumed.
  std::vector<uint32_t> Flatten() && {
    for (uint32_t x = 0; x < parent_.size(); ++x) parent_[x] = Find(x);
    return std::move(parent_);
  }

 private:
  std::vector<uint32_t> parent_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_DISJOINT_SETS_H_
