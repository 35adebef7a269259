#ifndef RIDGELINE_SERVER_LOGGING_H_
#define RIDGELINE_SERVER_LOGGING_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/time/time.h"

namespace ridgeline {

// The server's one log format: logfmt lines on stderr, each starting
// `ts=<RFC 3339 UTC, ms> level=<debug|info|warning|error> event=<name>`,
// then the event's own key=value fields. Strings are quoted and escaped, so
// a line never contains a newline and a parser never guesses.
enum class LogLevel { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3 };

// "debug", "info", "warning" or "error"; InvalidArgument otherwise.
absl::StatusOr<LogLevel> ParseLogLevel(absl::string_view name);
absl::string_view LogLevelName(LogLevel level);

// Lines below `level` are dropped (default info). gRPC's own lines: its
// errors always, its info and debug lines only at debug. Process-wide; call
// before serving.
void SetMinLogLevel(LogLevel level);
bool LogEnabled(LogLevel level);

// Routes gRPC's own log lines (gpr_log) into this format as event=grpc
// with its file, line and message. Process-wide; call before serving.
void RouteGrpcLogsToLogfmt();

// Builds one line; Write() emits it. Not thread-safe; each thread its own.
class LogLine {
 public:
  LogLine(LogLevel level, absl::string_view event,
          absl::Time when = absl::Now());

  // A quoted, escaped string value.
  LogLine& Add(absl::string_view key, absl::string_view value);
  LogLine& Add(absl::string_view key, const char* value) {
    return Add(key, absl::string_view(value));
  }
  LogLine& Add(absl::string_view key, const std::string& value) {
    return Add(key, absl::string_view(value));
  }
  LogLine& Add(absl::string_view key, int64_t value);
  LogLine& Add(absl::string_view key, int value) {
    return Add(key, static_cast<int64_t>(value));
  }
  // Fixed-point, `decimals` after the point.
  LogLine& Add(absl::string_view key, double value, int decimals);
  // A bare word (an identifier such as a status code name), unquoted.
  LogLine& AddWord(absl::string_view key, absl::string_view word);

  // The line so far, without its final '\n'.
  const std::string& text() const { return text_; }
  // Writes the line to stderr in one write(2) (concurrent lines never
  // interleave), if its level is enabled. A failed write is ignored: logging
  // must not fail a request.
  void Write() const;

 private:
  LogLevel level_;
  std::string text_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_LOGGING_H_
