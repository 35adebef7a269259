#ifndef RIDGELINE_CLIENT_RESULT_JSON_H_
#define RIDGELINE_CLIENT_RESULT_JSON_H_

#include <optional>
#include <string>
#include <vector>

#include "client/json_writer.h"
#include "core/detection_result.h"

namespace ridgeline {

// Where a result came from: the JSON's "source" object.
struct ResultSource {
  std::string file;        // The input path as given ("-": stdin).
  std::string sha256_hex;  // Of the input file's bytes, lowercase hex.
  std::string request_id;  // Sent with the call (file name + random suffix).
};

// The version of this build (CMake's project VERSION).
const char* RidgelineVersion();

struct ResultJsonOptions {
  // Timings and the request id differ run to run; without them the JSON is
  // a pure function of the input file and the parameters.
  bool include_timings = true;
  std::optional<ResultSource> source;  // Unset: no "source" object.
};

// The result as the JSON document of client/JSON_SCHEMA.md, ending in a
// newline. Deterministic: the same result gives the same bytes, whether it
// was computed in-process or came from a server.
std::string DetectionResultToJson(const DetectionResult& result,
                                  const ResultJsonOptions& options = {});

// The pieces of that document, for other documents that embed them (the
// match JSON): `parameters`, `intake` and `stats` objects, and the
// `timings` array.
void WriteParameters(const DetectOptions& options, JsonWriter* w);
void WriteIntake(const IntakeReport& report, JsonWriter* w);
void WriteStats(const DetectStats& stats, JsonWriter* w);
void WriteTimings(const std::vector<StageTiming>& timings, JsonWriter* w);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_RESULT_JSON_H_
