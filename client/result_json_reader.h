#ifndef RIDGELINE_CLIENT_RESULT_JSON_READER_H_
#define RIDGELINE_CLIENT_RESULT_JSON_READER_H_

#include <string>

#include "absl/status/statusor.h"
#include "core/detection_result.h"

namespace ridgeline {

// Reads back what `ridgeline detect` wrote (client/JSON_SCHEMA.md), as far
// as pictures and reports need it: mesh sizes, feature edges with their
// angles and curves, corners, curves and the patch segmentation. Counts
// and statistics are not read. InvalidArgument naming the path and the
// problem for text that is not such a document.
absl::StatusOr<DetectionResult> ReadResultJson(const std::string& path);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_RESULT_JSON_READER_H_
