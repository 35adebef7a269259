#include "server/request_log.h"

#include "server/logging.h"

namespace ridgeline {
namespace {

// Failures the server caused; a client's bad request is not the server's
// error.
LogLevel LevelFor(const std::string& status) {
  return status == "INTERNAL" || status == "UNKNOWN" || status == "DATA_LOSS"
             ? LogLevel::kError
             : LogLevel::kInfo;
}

LogLine RequestLine(const RequestLogEntry& e) {
  LogLine line(LevelFor(e.status), e.event, e.finished);
  line.Add("request_id", e.request_id)
      .Add("peer", e.peer)
      .Add("bytes", e.received_bytes);
  if (e.vertices >= 0) line.Add("vertices", e.vertices);
  if (e.faces >= 0) line.Add("faces", e.faces);
  if (e.feature_edges >= 0) line.Add("feature_edges", e.feature_edges);
  if (e.curves >= 0) line.Add("curves", e.curves);
  line.Add("queue_ms", e.queue_seconds * 1e3, 1)
      .Add("work_ms", e.work_seconds * 1e3, 1)
      .Add("total_ms", e.total_seconds * 1e3, 1)
      .AddWord("status", e.status);
  if (!e.message.empty()) line.Add("message", e.message);
  return line;
}

}  // namespace

std::string FormatRequestLog(const RequestLogEntry& e) {
  return RequestLine(e).text() + "\n";
}

void WriteRequestLog(const RequestLogEntry& entry) {
  RequestLine(entry).Write();
}

}  // namespace ridgeline
