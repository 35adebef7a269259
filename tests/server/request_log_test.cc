#include "server/request_log.h"

#include "absl/time/time.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

TEST(RequestLogTest, OneEscapedLine) {
  RequestLogEntry e;
  e.finished = absl::FromUnixMillis(1797180000123);
  e.request_id = "id \"quoted\"\nnext";
  e.peer = "ipv4:127.0.0.1:5";
  e.received_bytes = 42;
  e.vertices = 8;
  e.status = "INVALID_ARGUMENT";
  e.message = "bad\\thing";
  const std::string line = FormatRequestLog(e);
  EXPECT_EQ(line.find('\n'), line.size() - 1);
  EXPECT_THAT(line, ::testing::StartsWith("ts=2026-12-13T"));
  EXPECT_THAT(
      line, ::testing::HasSubstr("request_id=\"id \\\"quoted\\\"\\x0anext\""));
  EXPECT_THAT(line, ::testing::HasSubstr(" bytes=42 vertices=8 queue_ms="));
  EXPECT_THAT(line, ::testing::Not(::testing::HasSubstr("faces=")));
  EXPECT_THAT(line, ::testing::HasSubstr(
                        "status=INVALID_ARGUMENT message=\"bad\\\\thing\"\n"));
}

}  // namespace
}  // namespace ridgeline
