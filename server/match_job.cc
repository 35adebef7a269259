#include "server/match_job.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace {

absl::Status Named(const char* name, const absl::Status& status) {
  return absl::Status(status.code(),
                      absl::StrCat("mesh ", name, ": ", status.message()));
}

}  // namespace

absl::StatusOr<MatchReport> RunMatchJob(const MatchJob& job,
                                        const MeshLimits& limits,
                                        const RunControl& control) {
  if (control.stop != nullptr) RIDGELINE_RETURN_IF_ERROR(control.stop->Check());
  if (absl::Status s = ValidateDetectOptions(job.a.options); !s.ok()) {
    return Named("a", s);
  }
  if (absl::Status s = ValidateDetectOptions(job.b.options); !s.ok()) {
    return Named("b", s);
  }
  RIDGELINE_RETURN_IF_ERROR(ValidateMatchOptions(job.options));
  if (control.progress) control.progress("decode", 0.0);
  double seconds_a = 0, seconds_b = 0;
  absl::StatusOr<MeshArrays> a = DecodeUploadedMesh(
      job.a.encoded, job.a.sha256, limits, &seconds_a, control.stop);
  if (!a.ok()) return Named("a", a.status());
  if (control.stop != nullptr) RIDGELINE_RETURN_IF_ERROR(control.stop->Check());
  absl::StatusOr<MeshArrays> b = DecodeUploadedMesh(
      job.b.encoded, job.b.sha256, limits, &seconds_b, control.stop);
  if (!b.ok()) return Named("b", b.status());
  RIDGELINE_ASSIGN_OR_RETURN(
      MemoryReservation held,
      ReserveDetectionMemory(
          limits,
          static_cast<int64_t>(a->positions.size() + b->positions.size()),
          static_cast<int64_t>(a->triangles.size() + b->triangles.size())));
  RIDGELINE_ASSIGN_OR_RETURN(
      MatchReport report, DetectAndMatch(*a, job.a.options, *b, job.b.options,
                                         job.options, control));
  report.detection_a.timings.insert(report.detection_a.timings.begin(),
                                    StageTiming{"decode", seconds_a});
  report.detection_b.timings.insert(report.detection_b.timings.begin(),
                                    StageTiming{"decode", seconds_b});
  return report;
}

}  // namespace ridgeline
