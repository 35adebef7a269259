#include "core/tri_mesh_builder.h"

#include <utility>

namespace ridgeline {
namespace {

using HalfedgeHandle = TriMesh::HalfedgeHandle;
using VertexHandle = TriMesh::VertexHandle;

// A gap search longer than this is a vertex no real mesh has.
constexpr int kMaxRelinkSteps = 1 << 16;

// Puts `mesh` back to its vertices alone.
void Reset(size_t n_vertices, TriMesh& mesh) {
  mesh.resize(n_vertices, 0, 0);
  for (size_t v = 0; v < n_vertices; ++v) {
    mesh.set_isolated(VertexHandle(static_cast<int>(v)));
  }
}

}  // namespace

// The steps below are add_face's, in its order (OpenMesh's
// PolyConnectivity::add_face): only find_halfedge is replaced by the
// caller's `joined`, and the cases add_face would refuse or patch up make
// this return false instead.
bool BuildTriMeshConnectivity(const std::vector<std::array<uint32_t, 3>>& faces,
                              std::vector<uint32_t>& joined, size_t n_edges,
                              TriMesh& mesh) {
  const size_t n_vertices = mesh.n_vertices();
  const size_t n_faces = faces.size();
  mesh.resize(n_vertices, n_edges, n_faces);
  size_t next_edge = 0;
  // When a face makes the edge of a joined side, the later face's entry in
  // `joined` becomes that edge's other halfedge (flagged), so the later face
  // finds it without walking the mesh.
  constexpr uint32_t kMade = 0x80000000u;
  if (3 * n_faces >= kMade || 2 * n_edges >= kMade) return false;
  auto is_boundary_vertex = [&](VertexHandle v) {
    const HalfedgeHandle h = mesh.halfedge_handle(v);
    return !h.is_valid() || !mesh.face_handle(h).is_valid();
  };
  // add_face's deferred next-links: at most 3 x 3 relinks + 3 x 3 links.
  std::array<std::pair<HalfedgeHandle, HalfedgeHandle>, 18> cache;
  for (size_t f = 0; f < n_faces; ++f) {
    std::array<VertexHandle, 3> vh;
    for (int i = 0; i < 3; ++i) vh[i] = VertexHandle(static_cast<int>(faces[f][i]));
    std::array<HalfedgeHandle, 3> he;
    std::array<bool, 3> is_new;
    std::array<bool, 3> needs_adjust = {false, false, false};
    for (uint32_t i = 0; i < 3; ++i) {
      if (!is_boundary_vertex(vh[i])) {
        Reset(n_vertices, mesh);
        return false;
      }
      const uint32_t p = joined[3 * f + i];
      is_new[i] = p == kNotJoined || (p & kMade) == 0;
      if (is_new[i]) continue;
      he[i] = HalfedgeHandle(static_cast<int>(p & ~kMade));
      if (!mesh.is_boundary(he[i]) || mesh.from_vertex_handle(he[i]) != vh[i] ||
          mesh.to_vertex_handle(he[i]) != vh[(i + 1) % 3]) {
        Reset(n_vertices, mesh);
        return false;
      }
    }
    size_t cached = 0;
    // Two old sides meeting at a vertex whose boundary does not run from
    // one to the other: move the patch between them to another gap of that
    // vertex's boundary (faces added out of order, e.g. a shuffled soup).
    // OpenMesh versions differ only where no other gap exists; there this
    // gives up and leaves the face to add_face.
    for (int i = 0; i < 3; ++i) {
      const int ii = (i + 1) % 3;
      if (is_new[i] || is_new[ii]) continue;
      const HalfedgeHandle inner_prev = he[i];
      const HalfedgeHandle inner_next = he[ii];
      if (mesh.next_halfedge_handle(inner_prev) == inner_next) continue;
      HalfedgeHandle boundary_prev = mesh.opposite_halfedge_handle(inner_next);
      int steps = 0;
      do {
        boundary_prev = mesh.opposite_halfedge_handle(
            mesh.next_halfedge_handle(boundary_prev));
      } while (!mesh.is_boundary(boundary_prev) && ++steps < kMaxRelinkSteps);
      const HalfedgeHandle boundary_next = mesh.next_halfedge_handle(boundary_prev);
      if (steps >= kMaxRelinkSteps || boundary_prev == inner_prev ||
          boundary_next == inner_next) {
        Reset(n_vertices, mesh);
        return false;
      }
      cache[cached++] = {boundary_prev, mesh.next_halfedge_handle(inner_prev)};
      cache[cached++] = {mesh.prev_halfedge_handle(inner_next), boundary_next};
      cache[cached++] = {inner_prev, inner_next};
    }
    for (int i = 0; i < 3; ++i) {
      if (!is_new[i]) continue;
      if (next_edge == n_edges) {
        Reset(n_vertices, mesh);
        return false;
      }
      const HalfedgeHandle h(static_cast<int>(2 * next_edge++));
      mesh.set_vertex_handle(h, vh[(i + 1) % 3]);
      mesh.set_vertex_handle(mesh.opposite_halfedge_handle(h), vh[i]);
      he[i] = h;
      const uint32_t p = joined[3 * f + i];
      if (p != kNotJoined) {
        // A joined side always points at a later face here (an earlier one
        // would have made the edge); anything else is not a valid `joined`.
        if ((p & kMade) != 0 || p / 3 <= f || joined[p] != 3 * f + i) {
          Reset(n_vertices, mesh);
          return false;
        }
        joined[p] = kMade | static_cast<uint32_t>(h.idx() ^ 1);
      }
    }
    const TriMesh::FaceHandle fh(static_cast<int>(f));
    mesh.set_halfedge_handle(fh, he[2]);
    for (int i = 0; i < 3; ++i) {
      const int ii = (i + 1) % 3;
      const VertexHandle v = vh[ii];
      const HalfedgeHandle inner_prev = he[i];
      const HalfedgeHandle inner_next = he[ii];
      const int id = (is_new[i] ? 1 : 0) | (is_new[ii] ? 2 : 0);
      if (id != 0) {
        const HalfedgeHandle outer_prev = mesh.opposite_halfedge_handle(inner_next);
        const HalfedgeHandle outer_next = mesh.opposite_halfedge_handle(inner_prev);
        if (id == 1) {
          cache[cached++] = {mesh.prev_halfedge_handle(inner_next), outer_next};
          mesh.set_halfedge_handle(v, outer_next);
        } else if (id == 2) {
          const HalfedgeHandle boundary_next = mesh.next_halfedge_handle(inner_prev);
          cache[cached++] = {outer_prev, boundary_next};
          mesh.set_halfedge_handle(v, boundary_next);
        } else if (!mesh.halfedge_handle(v).is_valid()) {
          mesh.set_halfedge_handle(v, outer_next);
          cache[cached++] = {outer_prev, outer_next};
        } else {
          const HalfedgeHandle boundary_next = mesh.halfedge_handle(v);
          cache[cached++] = {mesh.prev_halfedge_handle(boundary_next), outer_next};
          cache[cached++] = {outer_prev, boundary_next};
        }
        cache[cached++] = {inner_prev, inner_next};
      } else {
        needs_adjust[ii] = mesh.halfedge_handle(v) == inner_next;
      }
      mesh.set_face_handle(he[i], fh);
    }
    for (size_t k = 0; k < cached; ++k) {
      mesh.set_next_halfedge_handle(cache[k].first, cache[k].second);
    }
    for (int i = 0; i < 3; ++i) {
      if (needs_adjust[i]) mesh.adjust_outgoing_halfedge(vh[i]);
    }
  }
  if (next_edge != n_edges) {
    Reset(n_vertices, mesh);
    return false;
  }
  return true;
}

}  // namespace ridgeline
