#include "server/malloc_policy.h"

#include <cstdlib>  // Defines __GLIBC__ on glibc systems.

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ridgeline {

void TuneMallocForDetection() {
#if defined(__GLIBC__)
  mallopt(M_ARENA_MAX, 1);
  // Everything from the heap, which is never given back: no page faults on
  // memory a previous request already touched.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, -1);
#endif
}

void ReleaseFreeMemory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace ridgeline
