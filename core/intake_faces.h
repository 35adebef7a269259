#ifndef RIDGELINE_CORE_INTAKE_FACES_H_
#define RIDGELINE_CORE_INTAKE_FACES_H_

#include <array>
#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "core/intake_report.h"
#include "core/mesh_arrays.h"
#include "core/mesh_intake.h"
#include "core/stop_token.h"

namespace ridgeline {

// Intake's face steps (core/mesh_intake.h): which input faces the mesh
// represents, which have no area, and where those take their normal from.
namespace intake {

// InvalidArgument naming the first vertex with a NaN/Inf coordinate, the
// first face with an out-of-range index, or an empty face list; also a mesh
// too large for intake's 32-bit ids. O(n).
absl::Status ValidateArrays(const MeshArrays& arrays);

// True when face t, on the corners' positions minus `origin` (as the mesh
// holds them), is zero-area by kZeroAreaRel (see IntakeMesh). O(1).
bool IsZeroArea(const MeshArrays& arrays, const std::array<uint32_t, 3>& t,
                const std::array<double, 3>& origin);

// Marks faces with a repeated index and later copies of a vertex set as not
// represented (live[f] = 0, else 1), counting both in `report`.
// Cancelled / DeadlineExceeded from `stop`. O(n) plus sorts of each
// vertex's few faces, on two threads for large meshes.
absl::Status DropDegenerateAndDuplicates(const MeshArrays& arrays,
                                         const StopToken* stop,
                                         std::vector<uint8_t>& live,
                                         IntakeReport& report);

// Counts the input vertices in no face at all (represented or not) into
// report.unreferenced_vertices. O(n).
void CountUnreferencedVertices(const MeshArrays& arrays, IntakeReport& report);

// IntakeMesh::normal_source_face from out.zero_area_face on the built mesh:
// the zero-area rule. O(n).
void AssignNormalSources(IntakeMesh& out);

}  // namespace intake

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_INTAKE_FACES_H_
