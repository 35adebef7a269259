#include "server/request_log.h"

#include <unistd.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/string_view.h"

namespace ridgeline {
namespace {

std::string Quoted(absl::string_view s) {
  std::string out = "\"";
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
  return out;
}

}  // namespace

std::string FormatRequestLog(const RequestLogEntry& e) {
  std::string line = absl::StrCat(
      "ts=", absl::FormatTime("%Y-%m-%dT%H:%M:%E3SZ", e.finished,
                              absl::UTCTimeZone()),
      " event=", e.event, " request_id=", Quoted(e.request_id),
      " peer=", Quoted(e.peer), " bytes=", e.received_bytes);
  if (e.vertices >= 0) absl::StrAppend(&line, " vertices=", e.vertices);
  if (e.faces >= 0) absl::StrAppend(&line, " faces=", e.faces);
  if (e.feature_edges >= 0) {
    absl::StrAppend(&line, " feature_edges=", e.feature_edges);
  }
  if (e.curves >= 0) absl::StrAppend(&line, " curves=", e.curves);
  absl::StrAppend(&line,
                  absl::StrFormat(" queue_ms=%.1f work_ms=%.1f total_ms=%.1f",
                                  e.queue_seconds * 1e3, e.work_seconds * 1e3,
                                  e.total_seconds * 1e3),
                  " status=", e.status);
  if (!e.message.empty()) absl::StrAppend(&line, " message=", Quoted(e.message));
  line += '\n';
  return line;
}

void WriteRequestLog(const RequestLogEntry& entry) {
  const std::string line = FormatRequestLog(entry);
  // A failed log write must not fail the request.
  ssize_t ignored = ::write(STDERR_FILENO, line.data(), line.size());
  (void)ignored;
}

}  // namespace ridgeline
