#include "server/logging.h"

#include <unistd.h>

#include <atomic>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "grpc/support/log.h"

namespace ridgeline {
namespace {

std::atomic<int> min_level{static_cast<int>(LogLevel::kInfo)};

void AppendQuoted(std::string& out, absl::string_view s) {
  out += '"';
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      absl::StrAppend(&out, absl::StrFormat("\\x%02x", u));
    } else {
      out += c;
    }
  }
  out += '"';
}

LogLevel FromGrpcSeverity(gpr_log_severity severity) {
  switch (severity) {
    case GPR_LOG_SEVERITY_DEBUG:
      return LogLevel::kDebug;
    case GPR_LOG_SEVERITY_INFO:
      return LogLevel::kInfo;
    default:
      return LogLevel::kError;
  }
}

void GrpcLogToLogfmt(gpr_log_func_args* args) {
  const LogLevel level = FromGrpcSeverity(args->severity);
  if (!LogEnabled(level)) return;
  LogLine(level, "grpc")
      .Add("file", args->file != nullptr ? args->file : "")
      .Add("line", args->line)
      .Add("message", args->message != nullptr ? args->message : "")
      .Write();
}

}  // namespace

absl::StatusOr<LogLevel> ParseLogLevel(absl::string_view name) {
  for (LogLevel l : {LogLevel::kDebug, LogLevel::kInfo, LogLevel::kWarning,
                     LogLevel::kError}) {
    if (name == LogLevelName(l)) return l;
  }
  return absl::InvalidArgumentError(absl::StrCat(
      "unknown log level \"", name, "\"; use debug, info, warning or error"));
}

absl::string_view LogLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug:
      return "debug";
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarning:
      return "warning";
    case LogLevel::kError:
      break;
  }
  return "error";
}

void SetMinLogLevel(LogLevel level) {
  min_level.store(static_cast<int>(level));
  // gRPC's INFO lines are its internals (pollers, epoll fds): only debug
  // lets them through; its ERROR lines pass at every level.
  gpr_set_log_verbosity(level == LogLevel::kDebug ? GPR_LOG_SEVERITY_DEBUG
                                                  : GPR_LOG_SEVERITY_ERROR);
}

bool LogEnabled(LogLevel level) {
  return static_cast<int>(level) >= min_level.load();
}

void RouteGrpcLogsToLogfmt() { gpr_set_log_function(GrpcLogToLogfmt); }

LogLine::LogLine(LogLevel level, absl::string_view event, absl::Time when)
    : level_(level) {
  text_ = absl::StrCat(
      "ts=",
      absl::FormatTime("%Y-%m-%dT%H:%M:%E3SZ", when, absl::UTCTimeZone()),
      " level=", LogLevelName(level), " event=", event);
}

LogLine& LogLine::Add(absl::string_view key, absl::string_view value) {
  absl::StrAppend(&text_, " ", key, "=");
  AppendQuoted(text_, value);
  return *this;
}

LogLine& LogLine::Add(absl::string_view key, int64_t value) {
  absl::StrAppend(&text_, " ", key, "=", value);
  return *this;
}

LogLine& LogLine::Add(absl::string_view key, double value, int decimals) {
  absl::StrAppend(&text_, " ", key, "=",
                  absl::StrFormat("%.*f", decimals, value));
  return *this;
}

LogLine& LogLine::AddWord(absl::string_view key, absl::string_view word) {
  absl::StrAppend(&text_, " ", key, "=", word);
  return *this;
}

void LogLine::Write() const {
  if (!LogEnabled(level_)) return;
  const std::string line = text_ + "\n";
  ssize_t ignored = ::write(STDERR_FILENO, line.data(), line.size());
  (void)ignored;
}

}  // namespace ridgeline
