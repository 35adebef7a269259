#ifndef RIDGELINE_CLIENT_BATCH_SUMMARY_H_
#define RIDGELINE_CLIENT_BATCH_SUMMARY_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "client/batch_runner.h"

namespace ridgeline {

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

// "OK", the status code's name, or "WRITE_FAILED" for a local write error.
std::string OutcomeStatusName(const FileOutcome& outcome);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_BATCH_SUMMARY_H_
