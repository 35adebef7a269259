#ifndef RIDGELINE_CLIENT_OUTPUT_PLAN_H_
#define RIDGELINE_CLIENT_OUTPUT_PLAN_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace ridgeline {

// The file name of `path` without folders and its last extension
// ("a/part.off" -> "part"); "-" (standard input) is "stdin".
std::string InputStem(const std::string& path);

// The JSON path of every input, decided before any work: `out_file` for a
// single input, else <out_dir>/<stem>.json. InvalidArgument, naming both
// inputs and the path, when two inputs would write one file (same stem in
// different folders, or a file given twice): a batch must never silently
// keep only one of them.
absl::StatusOr<std::vector<std::string>> PlanJsonPaths(
    const std::vector<std::string>& files, const std::string& out_file,
    const std::string& out_dir);

// Makes sure results can be written under `dir` before any work: creates
// it (and its parents) if missing, then creates and removes a probe file.
// FailedPrecondition naming the folder and the system's reason otherwise.
absl::Status PrepareOutputFolder(const std::string& dir);

// The folder `path` is in ("." for a bare name).
std::string FolderOf(const std::string& path);

// Writes `text` to `path` (truncating). A failure is local, never worth a
// retry: FailedPrecondition naming the path and the system's reason.
absl::Status WriteOutputFile(const std::string& path, const std::string& text);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_OUTPUT_PLAN_H_
