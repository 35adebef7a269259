#ifndef RIDGELINE_CLIENT_RESULT_JSON_H_
#define RIDGELINE_CLIENT_RESULT_JSON_H_

#include <string>

#include "client/json_writer.h"
#include "core/detection_result.h"

namespace ridgeline {

struct ResultJsonOptions {
  // Timings differ run to run; without them the JSON is a pure function of
  // the mesh and the parameters.
  bool include_timings = true;
};

// The result as the JSON document of client/JSON_SCHEMA.md, ending in a
// newline. Deterministic: the same result gives the same bytes, whether it
// was computed in-process or came from a server.
std::string DetectionResultToJson(const DetectionResult& result,
                                  const ResultJsonOptions& options = {});

// The pieces of that document, for other documents that embed them (the
// match JSON): `parameters`, `intake` and `stats` objects.
void WriteParameters(const DetectOptions& options, JsonWriter* w);
void WriteIntake(const IntakeReport& report, JsonWriter* w);
void WriteStats(const DetectStats& stats, JsonWriter* w);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_RESULT_JSON_H_
