#include "server/mesh_upload.h"

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(MeshUploadTest, ChecksTheDeclarationCheapestFirst) {
  const MeshUpload upload("mesh a: ", 100);
  const v1::DetectParameters defaults;
  absl::StatusOr<MeshDeclaration> zero = upload.Check(0, "", defaults);
  EXPECT_EQ(zero.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(zero.status().message(), "mesh a: total_bytes must be positive");
  absl::StatusOr<MeshDeclaration> big = upload.Check(101, "short", defaults);
  EXPECT_EQ(big.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(big.status().message(),
              HasSubstr("at most 100 (--max_upload_bytes)"));
  EXPECT_THAT(upload.Check(100, "short", defaults).status().message(),
              HasSubstr("32 raw bytes, got 5"));
  v1::DetectParameters bad;
  bad.set_face_angle_ratio(0.5);
  absl::StatusOr<MeshDeclaration> refused = upload.Check(100, "", bad);
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(refused.status().message()),
              StartsWith("mesh a: face_angle"));
  v1::DetectParameters unknown_rule;
  unknown_rule.add_rules_off("no_such_rule");
  absl::StatusOr<MeshDeclaration> unknown = upload.Check(100, "", unknown_rule);
  EXPECT_EQ(unknown.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(unknown.status().message()),
              StartsWith("mesh a: rules_off: unknown detector rule "
                         "\"no_such_rule\""));
  // Checking takes nothing.
  EXPECT_FALSE(upload.begun());
}

TEST(MeshUploadTest, TakesExactlyTheDeclaredBytesThenHandsThemOver) {
  MeshUpload upload("", 100);
  v1::DetectParameters parameters;
  parameters.set_short_length_edges(7);
  parameters.add_rules_off("second_look");
  const std::string digest(32, 'd');
  absl::StatusOr<MeshDeclaration> declared =
      upload.Check(5, digest, parameters);
  ASSERT_TRUE(declared.ok()) << declared.status();
  upload.Begin(*std::move(declared));
  EXPECT_TRUE(upload.begun());
  EXPECT_EQ(upload.total_bytes(), 5u);
  ASSERT_TRUE(upload.AddChunk("abc").ok());
  EXPECT_EQ(upload.Complete().message(),
            "truncated upload: received 3 of the 5 bytes the header declared");
  EXPECT_EQ(upload.AddChunk("def").message(),
            "the chunks exceed the 5 bytes the header declared");
  EXPECT_EQ(upload.buffer(), "abc");  // A refused chunk adds nothing.
  ASSERT_TRUE(upload.AddChunk("de").ok());
  EXPECT_TRUE(upload.Complete().ok());
  EXPECT_FALSE(upload.AddChunk("f").ok());
  DetectJob job = upload.TakeJob();
  EXPECT_EQ(job.encoded, "abcde");
  EXPECT_EQ(job.sha256, digest);
  EXPECT_EQ(job.options.short_length_edges, 7);
  EXPECT_FALSE(job.options.rules.second_look);
  EXPECT_TRUE(job.options.rules.crease_gaps);
}

TEST(MeshUploadTest, AnEmptyChunkIsHarmless) {
  MeshUpload upload("mesh b: ", 10);
  absl::StatusOr<MeshDeclaration> declared =
      upload.Check(1, "", v1::DetectParameters());
  ASSERT_TRUE(declared.ok());
  upload.Begin(*std::move(declared));
  EXPECT_TRUE(upload.AddChunk("").ok());
  EXPECT_THAT(std::string(upload.Complete().message()),
              StartsWith("mesh b: truncated upload: received 0 of the 1"));
}

}  // namespace
}  // namespace ridgeline
