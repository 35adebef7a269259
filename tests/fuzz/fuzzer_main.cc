// libFuzzer's entry, bound to one target by RIDGELINE_FUZZ_TARGET (see
// tests/fuzz/CMakeLists.txt).
#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return ridgeline::RIDGELINE_FUZZ_TARGET(data, size);
}
