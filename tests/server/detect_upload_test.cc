#include "server/detect_upload.h"

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/server/request_builders.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

TEST(AppendChunkTest, GrowsOnceToExactlyTheTotal) {
  constexpr uint64_t kTotal = (129u << 20) + 12345;
  std::string buffer;
  buffer.reserve(4 << 20);
  const std::string chunk(1 << 20, 'x');
  uint64_t largest = 0;
  while (buffer.size() < kTotal) {
    const std::string piece = chunk.substr(
        0, std::min<uint64_t>(chunk.size(), kTotal - buffer.size()));
    const uint64_t before = buffer.capacity();
    AppendChunk(piece, kTotal, &buffer);
    // While reallocating, the old and the new block coexist.
    if (buffer.capacity() != before) {
      largest = std::max<uint64_t>(largest, before + buffer.capacity());
    }
  }
  EXPECT_EQ(buffer.size(), kTotal);
  EXPECT_EQ(buffer.capacity(), kTotal);
  EXPECT_LE(largest, kTotal + (4 << 20));
}

TEST(DetectUploadTest, TakesOneHeaderThenExactlyTheDeclaredBytes) {
  DetectUpload upload(100);
  EXPECT_THAT(upload.Accept(DetectChunkOf("ab")).message(),
              HasSubstr("first message must be a header"));
  ASSERT_TRUE(upload.Accept(DetectHeaderOf(5)).ok());
  EXPECT_THAT(upload.Accept(DetectHeaderOf(5)).message(),
              HasSubstr("second header"));
  ASSERT_TRUE(upload.Accept(DetectChunkOf("abc")).ok());
  EXPECT_THAT(upload.Complete().message(), HasSubstr("received 3 of the 5"));
  EXPECT_THAT(upload.Accept(DetectChunkOf("def")).message(),
              HasSubstr("exceed the 5 bytes"));
  ASSERT_TRUE(upload.Accept(DetectChunkOf("de")).ok());
  EXPECT_TRUE(upload.Complete().ok());
  EXPECT_EQ(upload.TakeJob().encoded, "abcde");
}

TEST(DetectUploadTest, RefusesOversizedAndEmptyRequests) {
  DetectUpload upload(100);
  EXPECT_EQ(upload.Accept(DetectHeaderOf(101)).code(),
            absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(upload.Accept(DetectHeaderOf(0)).message(),
              HasSubstr("positive"));
  EXPECT_THAT(upload.Accept(v1::DetectRequest()).message(),
              HasSubstr("empty request message"));
  EXPECT_THAT(upload.Complete().message(), HasSubstr("without a header"));
}

}  // namespace
}  // namespace ridgeline
