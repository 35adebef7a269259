#include "client/progress_display.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace ridgeline {

ProgressDisplay::ProgressDisplay(std::FILE* stream, bool terminal,
                                 int total_files)
    : stream_(stream), terminal_(terminal), total_(total_files) {}

void ProgressDisplay::Update(const std::string& file, absl::string_view stage,
                             double fraction) {
  std::lock_guard<std::mutex> lock(mu_);
  auto& [last_stage, last_fraction] = running_[file];
  const bool new_stage = last_stage != stage;
  last_stage = std::string(stage);
  last_fraction = fraction;
  if (terminal_) {
    DrawLocked();
  } else if (new_stage) {
    absl::FPrintF(stream_, "%s: %s (%.0f%%)\n", file, stage, 100 * fraction);
  }
}

void ProgressDisplay::Done(const std::string& file) {
  std::lock_guard<std::mutex> lock(mu_);
  running_.erase(file);
  ++done_;
  if (terminal_) DrawLocked();
}

void ProgressDisplay::Clear() {
  std::lock_guard<std::mutex> lock(mu_);
  if (terminal_) absl::FPrintF(stream_, "\r\033[K");
  std::fflush(stream_);
}

void ProgressDisplay::DrawLocked() {
  // Files done count whole; running ones by their own fraction.
  double progress = done_;
  std::string detail;
  for (const auto& [file, state] : running_) {
    progress += std::clamp(state.second, 0.0, 1.0);
    if (detail.empty()) {
      const size_t slash = file.find_last_of('/');
      detail = absl::StrCat(
          slash == std::string::npos ? file : file.substr(slash + 1), ": ",
          state.first);
    }
  }
  const double share = total_ > 0 ? progress / total_ : 1.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(share * kWidth);
  absl::FPrintF(stream_, "\r\033[K[%s%s] %3.0f%% %d/%d %s",
                std::string(filled, '#'), std::string(kWidth - filled, '.'),
                100 * share, done_, total_, detail.substr(0, 50));
  std::fflush(stream_);
}

}  // namespace ridgeline
