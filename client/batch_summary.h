#ifndef RIDGELINE_CLIENT_BATCH_SUMMARY_H_
#define RIDGELINE_CLIENT_BATCH_SUMMARY_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "client/batch_runner.h"

namespace ridgeline {

// The summed columns of a batch; `files_ok` counts rows whose status is
// OK.
struct BatchTotals {
  int64_t files = 0, files_ok = 0, vertices = 0, faces = 0, feature_edges = 0,
          feature_vertices = 0, curves = 0, patches = 0, attempts = 0;
  double seconds = 0;
};
BatchTotals SumOutcomes(const std::vector<FileOutcome>& outcomes);

// One row per file (file, status, message, counts, attempts, seconds,
// json) and the totals, as a JSON document {"files": [...], "totals":
// {...}}. Deterministic but for the times.
std::string BatchSummaryJson(const std::vector<FileOutcome>& outcomes);

// The same rows as CSV (RFC 4180 quoting), a header first and a last row
// whose file is "TOTAL".
std::string BatchSummaryCsv(const std::vector<FileOutcome>& outcomes);

// Writes one of the two, chosen by the extension of `path` (.json or
// .csv); FailedPrecondition when it cannot be written.
absl::Status WriteBatchSummary(const std::string& path,
                               const std::vector<FileOutcome>& outcomes);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_BATCH_SUMMARY_H_
