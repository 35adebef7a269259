#ifndef RIDGELINE_PROTO_MATCH_CONVERSION_H_
#define RIDGELINE_PROTO_MATCH_CONVERSION_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/detect_and_match.h"
#include "core/feature_matching.h"
#include "proto/wire_conversion.h"
#include "ridgeline/v1/feature_service.pb.h"

namespace ridgeline {

// Unset fields take MatchOptions{}'s defaults; no validation here
// (ValidateMatchOptions does it).
MatchOptions MatchOptionsFromProto(const v1::MatchParameters& parameters);
// Every field set.
v1::MatchParameters MatchOptionsToProto(const MatchOptions& options);

// The response stream of one finished Match (feature_service.proto, rpc
// Match): both detections as Detect would stream them, then match batches
// below `max_batch_bytes` (long curves and correspondences split into
// `continued` parts), then the summary. Cost: O(size of the report).
std::vector<v1::MatchResponse> MatchReportToResponses(
    const MatchReport& report, absl::string_view request_id,
    int64_t received_bytes_a, int64_t received_bytes_b,
    size_t max_batch_bytes = 256 * 1024);

// Rebuilds a MatchReport from a Match response stream, message by message;
// progress is ignored.
class MatchAssembler {
 public:
  // InvalidArgument if the message breaks the protocol (anything after the
  // summary, a detection message out of place, an unknown enum value).
  absl::Status Add(const v1::MatchResponse& response);
  // The report once the summary arrived; InvalidArgument if none did, if a
  // detection was incomplete, or if the summary's counts disagree with the
  // batches.
  absl::StatusOr<MatchReport> Finish() &&;

 private:
  // One batch's items, each appended to its list (or to the list's last
  // item when that one was continued).
  absl::Status AddBatch(const v1::MatchBatch& batch);
  absl::Status AddUnmatchedCorner(const v1::UnmatchedCorner& corner);
  absl::Status AddUnmatchedCurve(const v1::UnmatchedCurve& curve);
  void AddMatchedCurve(const v1::MatchedCurve& curve);

  ResultAssembler detection_a_;
  ResultAssembler detection_b_;
  MatchResult match_;
  bool have_summary_ = false;
  // The last item of each splittable list was marked `continued`.
  bool curve_a_open_ = false, curve_b_open_ = false;
  bool unmatched_open_ = false, matched_open_ = false;
  v1::MatchSummary summary_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_PROTO_MATCH_CONVERSION_H_
