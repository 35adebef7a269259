#ifndef RIDGELINE_PROTO_WIRE_CONVERSION_H_
#define RIDGELINE_PROTO_WIRE_CONVERSION_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/detect_options.h"
#include "core/detection_result.h"
#include "ridgeline/v1/feature_service.pb.h"

namespace ridgeline {

// Parameters a request leaves unset take DetectOptions{}'s defaults (the one
// place defaults live); each name in rules_off switches that rule off.
// InvalidArgument naming an unknown rule and listing the known ones (SetRule);
// the values are not checked here: ValidateDetectOptions does it.
absl::StatusOr<DetectOptions> OptionsFromProto(
    const v1::DetectParameters& parameters);
// Every field set; rules_off lists each rule switched off, in RuleFields()
// order, so that OptionsFromProto(OptionsToProto(o)) == o.
v1::DetectParameters OptionsToProto(const DetectOptions& options);

// Corner kinds on the wire; InvalidArgument for an unknown value.
v1::CornerKind CornerKindToProto(CornerKind kind);
absl::StatusOr<CornerKind> CornerKindFromProto(v1::CornerKind kind);

// The response stream for one finished detection: result batches whose
// estimated encoded size stays below `max_batch_bytes` (a curve longer than
// that is split into `continued` parts), then the summary. `received_bytes`
// is the size of the encoded mesh; `request_id` is echoed.
// Cost: O(size of the result).
std::vector<v1::DetectResponse> ResultToResponses(
    const DetectionResult& result, absl::string_view request_id,
    int64_t received_bytes, size_t max_batch_bytes = 256 * 1024);

// Rebuilds a DetectionResult from a response stream, message by message.
// Progress messages are ignored (a caller may watch them itself).
class ResultAssembler {
 public:
  // InvalidArgument if the message breaks the protocol (anything after the
  // summary, a continued curve not followed by its continuation, an unknown
  // corner kind).
  absl::Status Add(const v1::DetectResponse& response);

  // The result once the summary arrived; InvalidArgument if none did or the
  // counts in the summary disagree with what the batches held.
  absl::StatusOr<DetectionResult> Finish() &&;

  // The summary's request id, once received.
  const std::string& request_id() const { return request_id_; }

 private:
  DetectionResult result_;
  bool have_summary_ = false;
  bool curve_open_ = false;  // The last curve was marked `continued`.
  std::string request_id_;
  int64_t expected_edges_ = 0;
  int64_t expected_corners_ = 0;
  int64_t expected_curves_ = 0;
  int64_t expected_patches_ = 0;
  int64_t expected_face_patches_ = 0;

  absl::Status AddBatch(const v1::ResultBatch& batch);
  // One curve message: a new curve, or the continuation of the last.
  void AddCurvePart(const v1::FeatureCurve& curve);
  void AddPatchBatch(const v1::ResultBatch& batch);
  absl::Status AddSummary(const v1::DetectSummary& summary);
};

}  // namespace ridgeline

#endif  // RIDGELINE_PROTO_WIRE_CONVERSION_H_
