#include "server/memory_budget.h"

#include <utility>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "server/metrics.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

TEST(MemoryBudgetTest, ReservesReleasesAndRefuses) {
  MemoryBudget budget(1000);
  absl::StatusOr<MemoryReservation> a = budget.Reserve(600, "the upload");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(budget.reserved(), 600);

  const absl::StatusOr<MemoryReservation> b = budget.Reserve(600, "the upload");
  EXPECT_EQ(b.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(b.status().message(), HasSubstr("retry later"));
  EXPECT_THAT(b.status().message(), HasSubstr("(--memory_budget)"));

  MemoryReservation moved = *std::move(a);
  EXPECT_EQ(budget.reserved(), 600);
  moved.Release();
  moved.Release();  // Once only.
  EXPECT_EQ(budget.reserved(), 0);
  {
    absl::StatusOr<MemoryReservation> c = budget.Reserve(1000, "x");
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(budget.reserved(), 1000);
  }
  EXPECT_EQ(budget.reserved(), 0);  // Released when destroyed.

  const absl::Status never = budget.Reserve(1001, "detecting 3 faces").status();
  EXPECT_THAT(never.message(), HasSubstr("detecting 3 faces needs"));
  EXPECT_THAT(never.message(), HasSubstr("whole budget"));
}

TEST(MemoryBudgetTest, EstimateScalesWithTheMesh) {
  EXPECT_EQ(
      DetectionMemoryEstimate(500'000, 1'000'000),
      1'000'000 * kDetectionBytesPerFace + 500'000 * kDetectionBytesPerVertex);
}

// The reasons ridgeline_rejections_total is labelled with.
TEST(MetricsTest, RejectionReasons) {
  using C = absl::StatusCode;
  EXPECT_EQ(RejectionReason(C::kUnauthenticated, "no token"),
            "unauthenticated");
  EXPECT_EQ(RejectionReason(C::kUnavailable, "the server is draining; retry"),
            "draining");
  EXPECT_EQ(RejectionReason(C::kUnavailable, "the server shut down"), "");
  EXPECT_EQ(RejectionReason(C::kResourceExhausted,
                            "the server is at capacity (6 requests in flight)"),
            "capacity");
  EXPECT_EQ(RejectionReason(C::kResourceExhausted,
                            "the mesh has 9 faces; at most 8 (--max_faces)"),
            "max_faces");
  EXPECT_EQ(RejectionReason(C::kResourceExhausted, "out of memory"),
            "out_of_memory");
  EXPECT_EQ(RejectionReason(C::kInvalidArgument, "bad (--x)"), "");
  EXPECT_EQ(RejectionReason(C::kOk, ""), "");
}

}  // namespace
}  // namespace ridgeline
