#ifndef RIDGELINE_SERVER_REQUEST_LOG_H_
#define RIDGELINE_SERVER_REQUEST_LOG_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/time/time.h"
#include "core/detection_result.h"

namespace ridgeline {

// What the server says about one finished request.
struct RequestLogEntry {
  absl::Time finished;
  std::string event = "detect";  // The rpc: "detect" or "match".
  std::string request_id;
  std::string peer;
  int64_t received_bytes = 0;
  int64_t vertices = -1;  // -1: never decoded.
  int64_t faces = -1;
  int64_t feature_edges = -1;  // -1: no result.
  int64_t curves = -1;
  double queue_seconds = 0;  // Admitted, fully received -> on a worker.
  double work_seconds = 0;   // On the worker: decode + detection.
  double total_seconds = 0;  // Call start -> finish.
  std::string status;        // Canonical code name, e.g. "OK".
  std::string message;
  // Detection stages in order (a Detect's "decode" first), for metrics.
  std::vector<StageTiming> stages;
};

// One line in the server's log format (server/logging.h): level info, or
// error for the server's own failures (INTERNAL, UNKNOWN, DATA_LOSS),
// `event` the rpc; ends in '\n'.
std::string FormatRequestLog(const RequestLogEntry& entry);

// Writes the line to stderr in one write(2), so lines from concurrent
// requests never interleave.
void WriteRequestLog(const RequestLogEntry& entry);

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_REQUEST_LOG_H_
