#ifndef RIDGELINE_TESTS_FUZZ_FUZZ_TARGETS_H_
#define RIDGELINE_TESTS_FUZZ_FUZZ_TARGETS_H_

#include <cstddef>
#include <cstdint>

namespace ridgeline {

// The fuzzed entry points, one per attack surface. Each takes any bytes,
// must neither crash nor leak nor allocate beyond its input's bound, and
// returns 0 (libFuzzer's convention). Shared by the libFuzzer binaries
// (clang -fsanitize=fuzzer) and fuzz_regression_test, which replays every
// input that once crashed one.

// A Draco upload through the server's decode path (declared-count checks,
// Draco, validation, the caps) and, if it decodes, the core's intake.
int FuzzDracoDecode(const uint8_t* data, size_t size);

// A mesh file through ReadMeshFile: the first byte picks the extension
// (obj, off, ply, stl), the rest is the file.
int FuzzMeshReader(const uint8_t* data, size_t size);

// A Detect request stream through DetectUpload: each message is a tag
// byte (0: header with a 2-byte total_bytes, 1: chunk of a 1-byte length,
// else: a 1-byte-long serialized DetectRequest) and its bytes.
int FuzzDetectUpload(const uint8_t* data, size_t size);

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_FUZZ_FUZZ_TARGETS_H_
