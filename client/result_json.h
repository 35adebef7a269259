#ifndef RIDGELINE_CLIENT_RESULT_JSON_H_
#define RIDGELINE_CLIENT_RESULT_JSON_H_

#include <string>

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

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_RESULT_JSON_H_
