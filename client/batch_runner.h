#ifndef RIDGELINE_CLIENT_BATCH_RUNNER_H_
#define RIDGELINE_CLIENT_BATCH_RUNNER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "client/feature_client.h"
#include "client/progress_display.h"
#include "client/result_json.h"
#include "core/detection_result.h"
#include "proto/draco_codec.h"

namespace ridgeline {

// How `ridgeline detect` processes its files.
struct BatchOptions {
  // Remote mode when set; otherwise the core runs in-process (--local).
  FeatureClient* client = nullptr;
  DetectCall call;  // Parameters apply to both modes; the rest to remote.
  RetryPolicy retry;
  DracoEncodeOptions encode;
  int jobs = 1;             // Files in flight at once.
  std::string out_file;     // -o: the one JSON output (one input only).
  std::string out_dir = ".";  // Otherwise <out_dir>/<stem>.json.
  ResultJsonOptions json;
};

// What became of one file.
struct FileOutcome {
  std::string file;
  absl::Status status;
  int64_t vertices = 0;
  int64_t faces = 0;
  int64_t feature_edges = 0;
  int64_t feature_vertices = 0;
  int64_t curves = 0;
  double seconds = 0;
  std::string json_path;  // Written when status is OK.
};

// The JSON path for `file` under `options` (-o, or out_dir/stem.json).
std::string JsonPathFor(const std::string& file, const BatchOptions& options);

// Runs every file (`options.jobs` at a time); a failed file does not stop
// the others. Each finished file's one-line summary goes to stdout as it
// finishes; progress goes to `display`. Outcomes are in input order.
std::vector<FileOutcome> RunBatch(const std::vector<std::string>& files,
                                  const BatchOptions& options,
                                  ProgressDisplay* display);

// "cube.obj: 98 vertices, 192 faces -> 48 feature edges, 8 feature vertices
// (8 junction), 12 curves (0 closed)".
std::string SummaryLine(const std::string& file, const DetectionResult& result);

// The final table: file, status, counts, time; one row per file.
std::string FormatOutcomeTable(const std::vector<FileOutcome>& outcomes);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_BATCH_RUNNER_H_
