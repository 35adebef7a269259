// GCC 12 reports OpenMesh's default-constructed VectorT (deliberately left
// uninitialized) as maybe-uninitialized once add_vertex is inlined here.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "core/intake_halfedges.h"

#include <algorithm>
#include <utility>

#include "core/intake_faces.h"
#include "core/intake_tables.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace intake {
namespace {

// Boundary loops: a boundary halfedge continues with the one boundary
// halfedge leaving its end vertex, which is also that vertex's halfedge
// (OpenMesh's convention for boundary vertices). Needs at most one outgoing
// boundary halfedge per vertex (see ConnectDirectly).
void LinkBoundaryLoops(TriMesh& mesh) {
  using OpenMesh::HalfedgeHandle;
  using OpenMesh::VertexHandle;
  std::vector<HalfedgeHandle> boundary_out(mesh.n_vertices());
  const int halfedges = static_cast<int>(mesh.n_halfedges());
  for (int i = 0; i < halfedges; ++i) {
    const HalfedgeHandle h(i);
    if (mesh.face_handle(h).is_valid()) continue;
    const VertexHandle from =
        mesh.to_vertex_handle(mesh.opposite_halfedge_handle(h));
    boundary_out[from.idx()] = h;
    mesh.set_halfedge_handle(from, h);
  }
  for (int i = 0; i < halfedges; ++i) {
    const HalfedgeHandle h(i);
    if (mesh.face_handle(h).is_valid()) continue;
    mesh.set_next_halfedge_handle(h,
                                  boundary_out[mesh.to_vertex_handle(h).idx()]);
  }
}

// Builds the half-edge connectivity straight from intake's own adjacency,
// with no search: every joined corner pair becomes one edge, every other
// corner an edge with a boundary twin. Valid only without non-manifold
// edges: then no two unjoined corners span the same pair of mesh vertices
// (distinct input edges have distinct vertex pairs, and an orientation cut
// always separates its endpoints' fans), and every mesh vertex has at most
// one outgoing boundary halfedge (one fan). add_face instead searches each
// vertex's fan for every face: 1M triangles take 165 instead of 265 ms of
// CPU here with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (huge pages: without
// them page faults dominate, 650 instead of 750 ms).
//
// Consumes `partner`: once corner p has made the edge it shares with a
// later corner c, partner[p] holds that halfedge's index for c to find (no
// extra per-corner array: on this kind of machine each fresh page of
// memory costs more than the work done in it).
//
// `n_edges` is the exact edge count: the mesh is sized once, and the edges
// and faces are then written in place (new_edge / new_face resize every
// property container per call, a third of this function's time).
absl::Status ConnectDirectly(const std::vector<uint32_t>& faces,
                             const std::vector<uint32_t>& corner_vertex,
                             std::vector<uint32_t>& partner,
                             const Orientation& orientation, size_t n_edges,
                             const StopToken* stop, TriMesh& mesh) {
  using OpenMesh::HalfedgeHandle;
  using OpenMesh::VertexHandle;
  mesh.resize(mesh.n_vertices(), n_edges, faces.size());
  size_t next_edge = 0;
  // new_edge(from, to), on the next edge of the sized mesh.
  auto make_edge = [&](VertexHandle from, VertexHandle to) {
    const HalfedgeHandle h(static_cast<int>(2 * next_edge++));
    mesh.set_vertex_handle(h, to);
    mesh.set_vertex_handle(mesh.opposite_halfedge_handle(h), from);
    return h;
  };
  for (size_t i = 0; i < faces.size(); ++i) {
    RIDGELINE_RETURN_IF_ERROR(PollStop(stop, i));
    const uint32_t f = faces[i];
    const bool flip = orientation.flip[f];
    const OpenMesh::FaceHandle fh(static_cast<int>(i));
    std::array<HalfedgeHandle, 3> h;
    for (int k = 0; k < 3; ++k) {
      const uint32_t c = 3 * f + k;
      // Corner c is the edge from vertex k to k+1, reversed on a flipped face.
      VertexHandle from(static_cast<int>(corner_vertex[c]));
      VertexHandle to(static_cast<int>(corner_vertex[3 * f + (k + 1) % 3]));
      if (flip) std::swap(from, to);
      const uint32_t p = partner[c];
      const bool joined = p != kNoIndex && !orientation.cut[c];
      if (joined && p < c) {
        h[k] = mesh.opposite_halfedge_handle(
            HalfedgeHandle(static_cast<int>(partner[p])));
      } else {
        if (next_edge == n_edges) {
          return absl::InternalError(
              "intake: edge count disagrees with the mesh");
        }
        h[k] = make_edge(from, to);
        if (joined) partner[c] = static_cast<uint32_t>(h[k].idx());
      }
      mesh.set_face_handle(h[k], fh);
      mesh.set_halfedge_handle(from, h[k]);
    }
    if (flip) {
      mesh.set_next_halfedge_handle(h[2], h[1]);
      mesh.set_next_halfedge_handle(h[1], h[0]);
      mesh.set_next_halfedge_handle(h[0], h[2]);
    } else {
      mesh.set_next_halfedge_handle(h[0], h[1]);
      mesh.set_next_halfedge_handle(h[1], h[2]);
      mesh.set_next_halfedge_handle(h[2], h[0]);
    }
    mesh.set_halfedge_handle(fh, h[0]);
  }
  if (next_edge != n_edges) {
    return absl::InternalError("intake: edge count disagrees with the mesh");
  }
  LinkBoundaryLoops(mesh);
  return absl::OkStatus();
}

// The general path, for meshes with non-manifold edges: OpenMesh's add_face
// (which also joins two faces left on a split non-manifold edge where they
// share both its mesh vertices). A face it refuses (not expected, see the
// header) is added on fresh vertex copies rather than lost.
absl::Status AddFaces(const std::vector<uint32_t>& corner_vertex,
                      const Orientation& orientation, const StopToken* stop,
                      IntakeMesh& out) {
  TriMesh& mesh = out.mesh;
  for (size_t i = 0; i < out.input_face.size(); ++i) {
    RIDGELINE_RETURN_IF_ERROR(PollStop(stop, i));
    const uint32_t f = out.input_face[i];
    std::array<OpenMesh::VertexHandle, 3> vh;
    for (int k = 0; k < 3; ++k) {
      vh[k] =
          OpenMesh::VertexHandle(static_cast<int>(corner_vertex[3 * f + k]));
    }
    if (orientation.flip[f]) std::swap(vh[1], vh[2]);
    OpenMesh::FaceHandle fh = mesh.add_face(vh[0], vh[1], vh[2]);
    if (!fh.is_valid()) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t iv = out.input_vertex[static_cast<size_t>(vh[k].idx())];
        vh[k] = mesh.add_vertex(mesh.point(vh[k]));
        out.input_vertex.push_back(iv);
      }
      mesh.add_face(vh[0], vh[1], vh[2]);
      ++out.report.detached_faces;
      out.report.split_vertex_copies += 3;
    }
  }
  return absl::OkStatus();
}

// The mesh's edge count: exact but for non-manifold pairs OpenMesh joins
// (one edge per joined corner pair, one per corner left alone).
size_t CountMeshEdges(const std::vector<uint8_t>& live, const EdgeTable& edges,
                      const Orientation& orientation) {
  const size_t nf = live.size();
  size_t edge_bound = 0;
  for (size_t f = 0; f < nf; ++f) {
    if (!live[f]) continue;
    for (uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
      const uint32_t p = edges.partner[c];
      edge_bound += (p == kNoIndex || orientation.cut[c] || c < p) ? 1 : 0;
    }
  }
  return edge_bound;
}

}  // namespace

absl::Status BuildHalfedgeMesh(const MeshArrays& arrays,
                               const std::array<double, 3>& origin,
                               const std::vector<uint8_t>& live,
                               EdgeTable& edges, const Orientation& orientation,
                               const FanVertices& vertices,
                               const StopToken* stop, IntakeMesh& out) {
  const size_t nf = arrays.triangles.size();
  IntakeReport& report = out.report;
  TriMesh& mesh = out.mesh;
  const size_t live_faces =
      static_cast<size_t>(std::count(live.begin(), live.end(), uint8_t{1}));
  const size_t edge_bound = CountMeshEdges(live, edges, orientation);
  mesh.reserve(out.input_vertex.size(), edge_bound, live_faces);
  // add_vertex, without its per-call resizing of every vertex property.
  mesh.resize(out.input_vertex.size(), 0, 0);
  for (size_t v = 0; v < out.input_vertex.size(); ++v) {
    const auto& p = arrays.positions[out.input_vertex[v]];
    mesh.set_point(
        OpenMesh::VertexHandle(static_cast<int>(v)),
        TriMesh::Point(p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]));
  }
  out.input_face.reserve(live_faces);
  out.zero_area_face.reserve(live_faces);
  for (size_t f = 0; f < nf; ++f) {
    RIDGELINE_RETURN_IF_ERROR(PollStop(stop, f));
    if (!live[f]) continue;
    out.input_face.push_back(static_cast<uint32_t>(f));
    const bool zero_area = IsZeroArea(arrays, arrays.triangles[f], origin);
    out.zero_area_face.push_back(zero_area);
    if (zero_area && report.zero_area_faces++ == 0) {
      report.first_zero_area_face = static_cast<int64_t>(f);
    }
  }
  if (edges.non_manifold_edges == 0) {
    RIDGELINE_RETURN_IF_ERROR(
        ConnectDirectly(out.input_face, vertices.corner_vertex, edges.partner,
                        orientation, edge_bound, stop, mesh));
  } else {
    RIDGELINE_RETURN_IF_ERROR(
        AddFaces(vertices.corner_vertex, orientation, stop, out));
  }
  return absl::OkStatus();
}

}  // namespace intake
}  // namespace ridgeline
