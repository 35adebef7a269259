#ifndef RIDGELINE_CORE_INTAKE_ORIENTATION_H_
#define RIDGELINE_CORE_INTAKE_ORIENTATION_H_

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "core/intake_edges.h"
#include "core/intake_report.h"
#include "core/mesh_arrays.h"
#include "core/stop_token.h"

namespace ridgeline {

// Intake's orientation step (core/mesh_intake.h).
namespace intake {

// Orientation: flip[f] says whether face f is reversed in the mesh. cut[c]
// marks two-face edges whose faces still disagree (not joined).
struct Orientation {
  std::vector<uint8_t> flip;
  std::vector<uint8_t> cut;
  int64_t components = 0;
};

// Orients each component of the live faces breadth first from its first
// face, keeping the majority's orientation (report.flipped_faces counts the
// minority), and cuts the two-face edges whose faces still disagree
// (report.orientation_cut_edges, non_orientable_components). O(n).
// Cancelled / DeadlineExceeded from `stop`.
absl::Status Orient(const MeshArrays& arrays, const std::vector<uint8_t>& live,
                    const EdgeTable& edges, const StopToken* stop,
                    Orientation& orientation, IntakeReport& report);

}  // namespace intake

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_INTAKE_ORIENTATION_H_
