#ifndef RIDGELINE_CLIENT_BATCH_RUNNER_H_
#define RIDGELINE_CLIENT_BATCH_RUNNER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "client/exports.h"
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
  int jobs = 1;  // Files in flight at once.
  // One JSON path per input (PlanJsonPaths: distinct, folders checked).
  std::vector<std::string> json_paths;
  ResultJsonOptions json;
  std::vector<ExportFormat> exports;  // Written beside each JSON.
  bool thumbnails = false;  // Render FileOutcome::thumbnail_png (--report).
  // A file that holds a copy of standard input: reported as "-".
  std::string stdin_copy;
};

// What became of one file.
struct FileOutcome {
  std::string file;  // As given ("-" for standard input).
  absl::Status status;
  // True when the result was computed but could not be written: a local
  // problem (disk, permissions), never worth a retry.
  bool write_failed = false;
  int attempts = 0;  // Calls made (remote; 1 in-process).
  int64_t vertices = 0;
  int64_t faces = 0;
  int64_t feature_edges = 0;
  int64_t feature_vertices = 0;
  int64_t curves = 0;
  int64_t patches = 0;
  IntakeReport intake;
  double seconds = 0;
  std::string json_path;  // Written when status is OK.
  std::string request_id;
  std::string thumbnail_png;  // A small picture, when asked for.
};

// Runs every file (`options.jobs` at a time); a failed file does not stop
// the others. Each finished file's one-line summary goes to stdout as it
// finishes, and each retry to stderr as it is decided; progress goes to
// `display`. When a file ran out of retries because no server answered
// (UNAVAILABLE), later files make one attempt each until some file
// succeeds again, so a batch against a dead server fails fast instead of
// waiting out the backoff for every file. Outcomes are in input order.
std::vector<FileOutcome> RunBatch(const std::vector<std::string>& files,
                                  const BatchOptions& options,
                                  ProgressDisplay* display);

// "cube.obj: 98 vertices, 192 faces -> 48 feature edges, 8 feature vertices
// (8 junction), 12 curves (0 closed), 6 patches".
std::string SummaryLine(const std::string& file, const DetectionResult& result);

// "OK", the status code's name, or "WRITE_FAILED" for a local write error.
std::string OutcomeStatusName(const FileOutcome& outcome);

// The final table: file, status, counts, attempts, time; one row per file.
std::string FormatOutcomeTable(const std::vector<FileOutcome>& outcomes);

// "part.off-3f9a1c0b": the file name and a random suffix, so a server's
// logs can be joined to the file.
std::string MakeRequestId(const std::string& file);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_BATCH_RUNNER_H_
