// Replays every input that once crashed, hung or over-allocated in a fuzz
// target (tests/fuzz/regressions/<target>/), in the ordinary build and in
// CI's sanitizer build. A new finding is added there as a file.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gtest/gtest.h"
#include "tests/fuzz/fuzz_targets.h"

namespace ridgeline {
namespace {

namespace fs = std::filesystem;

// Runs `target` on every file of regressions/`dir`; returns how many.
int Replay(const char* dir, int (*target)(const uint8_t*, size_t)) {
  int count = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(RIDGELINE_FUZZ_REGRESSIONS) / dir)) {
    if (entry.path().filename().string()[0] == '.') continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    const std::string input = bytes.str();
    SCOPED_TRACE(entry.path().string());
    EXPECT_EQ(
        target(reinterpret_cast<const uint8_t*>(input.data()), input.size()),
        0);
    ++count;
  }
  return count;
}

TEST(FuzzRegressionTest, EveryRecordedInputRunsClean) {
  const int replayed = Replay("draco", FuzzDracoDecode) +
                       Replay("reader", FuzzMeshReader) +
                       Replay("upload", FuzzDetectUpload);
  EXPECT_GT(replayed, 0);
}

}  // namespace
}  // namespace ridgeline
