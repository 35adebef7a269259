// GCC 12 reports OpenMesh's default-constructed VectorT (deliberately left
// uninitialized) as maybe-uninitialized once a mesh is constructed here.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "core/mesh_intake.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "core/disjoint_sets.h"
#include "core/intake_edges.h"
#include "core/intake_faces.h"
#include "core/intake_fans.h"
#include "core/intake_halfedges.h"
#include "core/intake_orientation.h"
#include "core/locality_order.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace {

using intake::AssignNormalSources;
using intake::BuildEdgeTable;
using intake::BuildHalfedgeMesh;
using intake::CountCutNonManifoldVertices;
using intake::CountUnreferencedVertices;
using intake::DropDegenerateAndDuplicates;
using intake::EdgeTable;
using intake::FanVertices;
using intake::JoinFans;
using intake::MarkNonManifoldEdges;
using intake::NumberFanVertices;
using intake::Orient;
using intake::Orientation;
using intake::ValidateArrays;

// The whole construction on validated arrays, into `out` (OpenMesh meshes
// cannot be moved, only copied, so the result is built where it will be
// returned). Mesh points are the positions minus `origin`. The steps in
// order: represented faces, edge table, orientation, fans, half-edge mesh.
absl::Status BuildInto(const MeshArrays& arrays,
                       const std::array<double, 3>& origin,
                       const StopToken* stop, IntakeMesh& out) {
  RIDGELINE_RETURN_IF_ERROR(CheckStop(stop));
  IntakeReport& report = out.report;
  report.input_vertices = static_cast<int64_t>(arrays.positions.size());
  report.input_faces = static_cast<int64_t>(arrays.triangles.size());

  std::vector<uint8_t> live;
  RIDGELINE_RETURN_IF_ERROR(
      DropDegenerateAndDuplicates(arrays, stop, live, report));

  EdgeTable edges;
  RIDGELINE_RETURN_IF_ERROR(BuildEdgeTable(arrays, live, stop, edges));
  report.non_manifold_edges = edges.non_manifold_edges;

  Orientation orientation;
  RIDGELINE_RETURN_IF_ERROR(
      Orient(arrays, live, edges, stop, orientation, report));
  report.components = orientation.components;

  FanVertices vertices;
  {
    DisjointSets fans(3 * arrays.triangles.size());
    RIDGELINE_RETURN_IF_ERROR(
        JoinFans(arrays, edges, orientation, stop, fans, vertices.any_cut));
    CountUnreferencedVertices(arrays, report);
    RIDGELINE_RETURN_IF_ERROR(NumberFanVertices(arrays, live, std::move(fans),
                                                stop, vertices,
                                                out.input_vertex, report));
  }
  CountCutNonManifoldVertices(arrays, edges, orientation, vertices,
                              out.input_vertex.size(), report);

  RIDGELINE_RETURN_IF_ERROR(BuildHalfedgeMesh(
      arrays, origin, live, edges, orientation, vertices, stop, out));
  MarkNonManifoldEdges(arrays, edges, out);
  AssignNormalSources(out);

  const TriMesh& mesh = out.mesh;
  for (auto eh : mesh.edges()) report.boundary_edges += mesh.is_boundary(eh);
  report.mesh_vertices = static_cast<int64_t>(mesh.n_vertices());
  report.mesh_faces = static_cast<int64_t>(mesh.n_faces());
  return absl::OkStatus();
}

// After building on renumbered arrays: ids back to the caller's, and the
// report's first_* faces recomputed in the caller's face order.
void MapBack(const MeshArrays& arrays, const LocalityOrder& order,
             IntakeMesh& out) {
  for (uint32_t& v : out.input_vertex) v = order.vertex_of[v];
  for (uint32_t& f : out.input_face) f = order.face_of[f];
  IntakeReport& report = out.report;
  const size_t nf = arrays.triangles.size();
  std::vector<uint8_t> represented(nf, 0);
  for (uint32_t f : out.input_face) represented[f] = 1;
  report.first_repeated_index_face = 0;
  report.first_duplicate_face = 0;
  bool repeated_found = false, duplicate_found = false;
  for (size_t f = 0; f < nf && !(repeated_found && duplicate_found); ++f) {
    if (represented[f]) continue;
    const auto& t = arrays.triangles[f];
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    bool& found = repeated ? repeated_found : duplicate_found;
    if (found) continue;
    found = true;
    (repeated ? report.first_repeated_index_face
              : report.first_duplicate_face) = static_cast<int64_t>(f);
  }
  int64_t first_zero = std::numeric_limits<int64_t>::max();
  for (size_t mf = 0; mf < out.zero_area_face.size(); ++mf) {
    if (out.zero_area_face[mf])
      first_zero = std::min<int64_t>(first_zero, out.input_face[mf]);
  }
  report.first_zero_area_face = report.zero_area_faces > 0 ? first_zero : 0;
}

// Validates, then builds in the caller's order or, when that is scattered,
// in a locality order mapped back at the end (see the header).
absl::Status BuildValidated(const MeshArrays& arrays, const StopToken* stop,
                            IntakeMesh& out) {
  RIDGELINE_RETURN_IF_ERROR(ValidateArrays(arrays));
  const std::array<double, 3> origin = BoundingBoxCentre(arrays);
  if (!NeedsLocalityOrder(arrays)) return BuildInto(arrays, origin, stop, out);
  const LocalityOrder order = ComputeLocalityOrder(arrays);
  {
    const MeshArrays local = Renumber(arrays, order, origin);
    RIDGELINE_RETURN_IF_ERROR(BuildInto(local, {0, 0, 0}, stop, out));
  }
  out.report.input_vertices = static_cast<int64_t>(arrays.positions.size());
  out.report.input_faces = static_cast<int64_t>(arrays.triangles.size());
  MapBack(arrays, order, out);
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<IntakeMesh> BuildIntakeMesh(const MeshArrays& arrays,
                                           const StopToken* stop) {
  absl::StatusOr<IntakeMesh> result(absl::in_place);
  absl::Status status = BuildValidated(arrays, stop, *result);
  if (!status.ok()) result = std::move(status);
  return result;  // The one return: named return value optimization.
}

absl::StatusOr<std::unique_ptr<IntakeMesh>> BuildIntakeMeshOnHeap(
    const MeshArrays& arrays, const StopToken* stop) {
  auto mesh = std::make_unique<IntakeMesh>();
  RIDGELINE_RETURN_IF_ERROR(BuildValidated(arrays, stop, *mesh));
  return mesh;
}

}  // namespace ridgeline
