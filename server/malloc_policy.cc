#include "server/malloc_policy.h"

#include <cstdlib>  // Defines __GLIBC__ on glibc systems.

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ridgeline {

void UseOneMallocArena() {
#if defined(__GLIBC__) && defined(M_ARENA_MAX)
  mallopt(M_ARENA_MAX, 1);
#endif
}

}  // namespace ridgeline
