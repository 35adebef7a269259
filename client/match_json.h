#ifndef RIDGELINE_CLIENT_MATCH_JSON_H_
#define RIDGELINE_CLIENT_MATCH_JSON_H_

#include <string>

#include "client/result_json.h"
#include "core/detect_and_match.h"

namespace ridgeline {

// A Match report as the JSON document of client/JSON_SCHEMA.md ("Match"),
// ending in a newline. Deterministic: the same report gives the same bytes,
// computed in-process or received from a server. `options.include_timings`
// false leaves out the only run-dependent parts.
std::string MatchReportToJson(const MatchReport& report,
                              const ResultJsonOptions& options = {});

// One line for a person (no newline): how many corners and curves matched
// of each side's, and how many stayed unmatched on each side.
std::string MatchSummaryLine(const MatchReport& report);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_MATCH_JSON_H_
