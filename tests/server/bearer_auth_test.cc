#include "server/bearer_auth.h"

#include <map>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

using Metadata = std::multimap<grpc::string_ref, grpc::string_ref>;

TEST(BearerAuthTest, AcceptsOnlyTheExactBearerToken) {
  EXPECT_TRUE(
      CheckBearerToken(Metadata{{"authorization", "Bearer tok"}}, "tok").ok());
  for (const Metadata& bad :
       {Metadata{}, Metadata{{"authorization", "Bearer tok2"}},
        Metadata{{"authorization", "Bearer to"}},
        Metadata{{"authorization", "Basic tok"}},
        Metadata{{"authorization", "bearer tok"}},
        Metadata{{"authorization", "Bearer "}},
        Metadata{{"authorization", "Bearer tok"},
                 {"authorization", "Bearer tok"}},
        Metadata{{"x-token", "tok"}}}) {
    const absl::Status status = CheckBearerToken(bad, "tok");
    EXPECT_EQ(status.code(), absl::StatusCode::kUnauthenticated);
    EXPECT_THAT(status.message(), ::testing::Not(::testing::HasSubstr("tok ")));
  }
}

}  // namespace
}  // namespace ridgeline
