#ifndef RIDGELINE_CORE_STAGE_CLOCK_H_
#define RIDGELINE_CORE_STAGE_CLOCK_H_

#include <vector>

#include "absl/status/status.h"
#include "absl/time/time.h"
#include "core/detect.h"
#include "core/detection_result.h"

namespace ridgeline {

// Times the stages of one run (a detection, a match) and reports progress
// as they start, through the caller's RunControl. Stages run one at a time:
// starting one closes the one before. Not thread-safe; `control` and
// `timings` must outlive it. Each call is O(1) (a clock read, the stop
// token's check).
class StageClock {
 public:
  StageClock(const RunControl& control, std::vector<StageTiming>& timings)
      : control_(control), timings_(timings) {}

  // Closes the running stage (if any), then opens `stage` at `fraction` of
  // the whole run, reporting it as progress. Cancelled / DeadlineExceeded
  // (and no stage opened) if the caller asked to stop.
  absl::Status Start(const char* stage, double fraction);

  // The stop token's verdict: OK while the run may go on (always, without a
  // token).
  absl::Status Check() const;

  // Reports progress without opening a stage (a long stage's advance).
  void Progress(const char* stage, double fraction) const;

  // Appends the running stage's wall time to `timings`, if one is running.
  void Close();

 private:
  const RunControl& control_;
  std::vector<StageTiming>& timings_;
  const char* stage_ = nullptr;  // The running stage, if any.
  absl::Time started_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_STAGE_CLOCK_H_
