#include "core/stage_clock.h"

#include <string>
#include <utility>
#include <vector>

#include "core/stop_token.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

using ::testing::ElementsAre;
using ::testing::Pair;

struct Recorder {
  std::vector<std::pair<std::string, double>> progress;
  RunControl Control(const StopToken* stop = nullptr) {
    RunControl control;
    control.stop = stop;
    control.progress = [this](std::string_view stage, double fraction) {
      progress.emplace_back(std::string(stage), fraction);
    };
    return control;
  }
};

std::vector<std::string> StageNames(const std::vector<StageTiming>& timings) {
  std::vector<std::string> names;
  for (const StageTiming& t : timings) {
    EXPECT_GE(t.seconds, 0) << t.stage;
    names.push_back(t.stage);
  }
  return names;
}

TEST(StageClockTest, EachStartClosesTheStageBefore) {
  Recorder recorder;
  const RunControl control = recorder.Control();
  std::vector<StageTiming> timings;
  StageClock clock(control, timings);
  ASSERT_TRUE(clock.Start("intake", 0.0).ok());
  EXPECT_TRUE(timings.empty());
  ASSERT_TRUE(clock.Start("measures", 0.25).ok());
  clock.Progress("measures", 0.5);
  clock.Close();
  clock.Close();  // Nothing running: nothing added.
  EXPECT_THAT(StageNames(timings), ElementsAre("intake", "measures"));
  EXPECT_THAT(recorder.progress,
              ElementsAre(Pair("intake", 0.0), Pair("measures", 0.25),
                          Pair("measures", 0.5)));
}

TEST(StageClockTest, WorksWithoutProgressOrStop) {
  const RunControl control;
  std::vector<StageTiming> timings;
  StageClock clock(control, timings);
  EXPECT_TRUE(clock.Check().ok());
  ASSERT_TRUE(clock.Start("only", 0.0).ok());
  clock.Progress("only", 0.5);
  clock.Close();
  EXPECT_THAT(StageNames(timings), ElementsAre("only"));
}

TEST(StageClockTest, StopEndsTheRunningStageAndOpensNoOther) {
  StopToken stop;
  Recorder recorder;
  const RunControl control = recorder.Control(&stop);
  std::vector<StageTiming> timings;
  StageClock clock(control, timings);
  ASSERT_TRUE(clock.Start("first", 0.0).ok());
  EXPECT_TRUE(clock.Check().ok());
  stop.RequestStop();
  EXPECT_EQ(clock.Check().code(), absl::StatusCode::kCancelled);
  EXPECT_EQ(clock.Start("second", 0.5).code(), absl::StatusCode::kCancelled);
  clock.Close();
  EXPECT_THAT(StageNames(timings), ElementsAre("first"));
  EXPECT_THAT(recorder.progress, ElementsAre(Pair("first", 0.0)));
}

TEST(StageClockTest, PassedDeadlineStops) {
  const StopToken stop(absl::InfinitePast());
  const RunControl control{&stop, {}};
  std::vector<StageTiming> timings;
  StageClock clock(control, timings);
  EXPECT_EQ(clock.Start("late", 0.0).code(),
            absl::StatusCode::kDeadlineExceeded);
  EXPECT_TRUE(timings.empty());
}

}  // namespace
}  // namespace ridgeline
