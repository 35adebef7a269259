#include "core/detect_and_match.h"

#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace {

// Forwards `control`, reporting progress as `prefix/stage` over the part
// [from, from + span] of the whole task.
RunControl Part(const RunControl& control, const char* prefix, double from,
                double span) {
  RunControl part;
  part.stop = control.stop;
  if (control.progress) {
    part.progress = [&control, prefix, from, span](std::string_view stage,
                                                   double fraction) {
      control.progress(
          absl::StrCat(prefix, "/",
                       absl::string_view(stage.data(), stage.size())),
          from + span * fraction);
    };
  }
  return part;
}

absl::Status Named(const char* name, const absl::Status& status) {
  if (status.code() == absl::StatusCode::kCancelled ||
      status.code() == absl::StatusCode::kDeadlineExceeded) {
    return status;
  }
  return absl::Status(status.code(),
                      absl::StrCat("mesh ", name, ": ", status.message()));
}

}  // namespace

absl::StatusOr<MatchReport> DetectAndMatch(const MeshArrays& mesh_a,
                                           const DetectOptions& options_a,
                                           const MeshArrays& mesh_b,
                                           const DetectOptions& options_b,
                                           const MatchOptions& match_options,
                                           const RunControl& control) {
  // Bad match options cost no detection.
  RIDGELINE_RETURN_IF_ERROR(ValidateMatchOptions(match_options));
  MatchReport report;
  {
    auto a = DetectFeatures(mesh_a, options_a, Part(control, "a", 0.0, 0.4));
    if (!a.ok()) return Named("a", a.status());
    report.detection_a = *std::move(a);
  }
  {
    auto b = DetectFeatures(mesh_b, options_b, Part(control, "b", 0.4, 0.4));
    if (!b.ok()) return Named("b", b.status());
    report.detection_b = *std::move(b);
  }
  RIDGELINE_ASSIGN_OR_RETURN(
      report.match,
      MatchFeatures(mesh_a, report.detection_a, mesh_b, report.detection_b,
                    match_options, Part(control, "match", 0.8, 0.2)));
  return report;
}

}  // namespace ridgeline
