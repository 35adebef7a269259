#include "core/stop_token.h"

#include "absl/time/clock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

TEST(StopTokenTest, CheckStopWithoutATokenIsOk) {
  EXPECT_TRUE(CheckStop(nullptr).ok());
  EXPECT_TRUE(PollStop(nullptr, 0).ok());
}

TEST(StopTokenTest, PollStopChecksEveryCheapStepsOnly) {
  StopToken stop;
  stop.RequestStop();
  EXPECT_EQ(PollStop(&stop, 0).code(), absl::StatusCode::kCancelled);
  EXPECT_TRUE(PollStop(&stop, 1).ok());
  EXPECT_TRUE(PollStop(&stop, kStopPollCheapSteps - 1).ok());
  EXPECT_EQ(PollStop(&stop, kStopPollCheapSteps).code(),
            absl::StatusCode::kCancelled);
  EXPECT_EQ(PollStop(&stop, 3 * kStopPollCheapSteps).code(),
            absl::StatusCode::kCancelled);
}

TEST(StopTokenTest, PollStopReportsAPassedDeadline) {
  const StopToken late(absl::Now() - absl::Seconds(1));
  EXPECT_EQ(PollStop(&late, 0).code(), absl::StatusCode::kDeadlineExceeded);
  const StopToken early(absl::Now() + absl::Hours(1));
  EXPECT_TRUE(PollStop(&early, 0).ok());
}

}  // namespace
}  // namespace ridgeline
