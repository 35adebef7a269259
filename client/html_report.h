#ifndef RIDGELINE_CLIENT_HTML_REPORT_H_
#define RIDGELINE_CLIENT_HTML_REPORT_H_

#include <string>
#include <vector>

#include "client/batch_runner.h"
#include "core/intake_report.h"

namespace ridgeline {

// What intake found that a user should know, e.g. "2 duplicate faces, 12
// boundary edges, 3 components"; "clean" when nothing (components are
// listed only when more than one).
std::string IntakeFindings(const IntakeReport& report);

// One self-contained HTML page for a batch: a table (id "results") with
// one row per file — thumbnail (the outcome's PNG, embedded), status and
// message, counts, intake findings, attempts, seconds — and a totals row
// in its <tfoot>. No external resources, so it opens anywhere.
std::string BatchReportHtml(const std::vector<FileOutcome>& outcomes);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_HTML_REPORT_H_
