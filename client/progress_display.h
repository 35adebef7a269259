#ifndef RIDGELINE_CLIENT_PROGRESS_DISPLAY_H_
#define RIDGELINE_CLIENT_PROGRESS_DISPLAY_H_

#include <cstdio>
#include <map>
#include <mutex>
#include <string>

#include "absl/strings/string_view.h"

namespace ridgeline {

// Shows how a batch is going on a stream (stderr): on a terminal one bar
// redrawn in place (files done, plus the running files' stages); otherwise
// plain lines, one per stage change, so logs stay readable. Thread-safe.
class ProgressDisplay {
 public:
  ProgressDisplay(std::FILE* stream, bool terminal, int total_files);

  void Update(const std::string& file, absl::string_view stage,
              double fraction);
  // `file` finished (either way); clears its line on a terminal.
  void Done(const std::string& file);
  // Erases the bar before other output, so it is not interleaved.
  void Clear();

 private:
  void DrawLocked();

  std::FILE* stream_;
  const bool terminal_;
  const int total_;
  int done_ = 0;
  std::mutex mu_;
  std::map<std::string, std::pair<std::string, double>> running_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_PROGRESS_DISPLAY_H_
