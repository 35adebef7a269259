#include "server/match_upload.h"

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/server/request_builders.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

TEST(MatchUploadTest, TakesOneHeaderThenEachMeshsDeclaredBytes) {
  MatchUpload upload(100);
  EXPECT_EQ(upload.Accept(ChunkA("ab")).message(),
            "the first message must be a header");
  ASSERT_TRUE(upload.Accept(MatchHeaderOf(3, 2)).ok());
  EXPECT_EQ(upload.declared_bytes(), 5u);
  EXPECT_EQ(upload.Accept(MatchHeaderOf(3, 2)).message(),
            "a second header arrived");
  ASSERT_TRUE(upload.Accept(ChunkB("x")).ok());  // Any order.
  ASSERT_TRUE(upload.Accept(ChunkA("ab")).ok());
  EXPECT_EQ(upload.received_bytes(), 3u);
  EXPECT_EQ(upload.Complete().message(),
            "mesh a: truncated upload: received 2 of the 3 bytes the header "
            "declared");
  EXPECT_EQ(upload.Accept(ChunkB("yz")).message(),
            "mesh b: the chunks exceed the 2 bytes the header declared");
  ASSERT_TRUE(upload.Accept(ChunkA("c")).ok());
  EXPECT_THAT(upload.Complete().message(),
              HasSubstr("mesh b: truncated upload: received 1 of the 2"));
  ASSERT_TRUE(upload.Accept(ChunkB("y")).ok());
  EXPECT_TRUE(upload.Complete().ok());
  MatchJob job = upload.TakeJob();
  EXPECT_EQ(job.a.encoded, "abc");
  EXPECT_EQ(job.b.encoded, "xy");
}

TEST(MatchUploadTest, RefusesABadHeaderBeforeTakingAnything) {
  MatchUpload upload(100);
  EXPECT_EQ(upload.Accept(MatchHeaderOf(0, 2)).message(),
            "mesh a: total_bytes must be positive");
  absl::Status big = upload.Accept(MatchHeaderOf(2, 101));
  EXPECT_EQ(big.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(big.message(), HasSubstr("mesh b: the mesh is 101 bytes"));
  v1::MatchRequest bad_match = MatchHeaderOf(2, 2);
  bad_match.mutable_header()->mutable_parameters()->set_curve_tolerance_rel(-1);
  EXPECT_THAT(upload.Accept(bad_match).message(),
              HasSubstr("curve_tolerance_rel must be finite and > 0"));
  EXPECT_FALSE(upload.have_header());
  EXPECT_EQ(upload.declared_bytes(), 0u);
  EXPECT_EQ(upload.Accept(v1::MatchRequest()).message(),
            "an empty request message");
  EXPECT_EQ(upload.Complete().message(),
            "the request stream ended without a header");
}

TEST(MatchUploadTest, HandsBothMeshesOptionsAndTheMatchOptionsOver) {
  MatchUpload upload(100);
  v1::MatchRequest header = MatchHeaderOf(1, 1);
  header.mutable_header()->mutable_mesh_a()->set_sha256(std::string(32, 'a'));
  header.mutable_header()
      ->mutable_mesh_b()
      ->mutable_parameters()
      ->set_short_length_edges(9);
  header.mutable_header()->mutable_parameters()->set_corner_tolerance_rel(
      0.125);
  ASSERT_TRUE(upload.Accept(header).ok());
  ASSERT_TRUE(upload.Accept(ChunkA("a")).ok());
  ASSERT_TRUE(upload.Accept(ChunkB("b")).ok());
  MatchJob job = upload.TakeJob();
  EXPECT_EQ(job.a.sha256, std::string(32, 'a'));
  EXPECT_TRUE(job.b.sha256.empty());
  EXPECT_EQ(job.b.options.short_length_edges, 9);
  EXPECT_EQ(job.a.options.short_length_edges,
            DetectOptions().short_length_edges);
  EXPECT_EQ(job.options.corner_tolerance_rel, 0.125);
}

}  // namespace
}  // namespace ridgeline
