#include "core/stage_clock.h"

#include "absl/time/clock.h"
#include "core/status_macros.h"
#include "core/stop_token.h"

namespace ridgeline {

absl::Status StageClock::Start(const char* stage, double fraction) {
  Close();
  RIDGELINE_RETURN_IF_ERROR(Check());
  Progress(stage, fraction);
  stage_ = stage;
  started_ = absl::Now();
  return absl::OkStatus();
}

absl::Status StageClock::Check() const { return CheckStop(control_.stop); }

void StageClock::Progress(const char* stage, double fraction) const {
  if (control_.progress) control_.progress(stage, fraction);
}

void StageClock::Close() {
  if (stage_ == nullptr) return;
  timings_.push_back(
      StageTiming{stage_, absl::ToDoubleSeconds(absl::Now() - started_)});
  stage_ = nullptr;
}

}  // namespace ridgeline
