#ifndef RIDGELINE_CORE_TRI_MESH_BUILDER_H_
#define RIDGELINE_CORE_TRI_MESH_BUILDER_H_

#include <array>
#include <cstdint>
#include <vector>

#include "core/tri_mesh.h"

namespace ridgeline {

// Builds the half-edge connectivity that calling mesh.add_face(v0, v1, v2)
// once per face, in order, would build -- the same edge numbering, halfedge
// directions, next/prev links and outgoing halfedge of every vertex, bit
// for bit -- without add_face's searches: the caller already knows which
// faces are joined along which side.
//
// Inputs: `mesh` holds exactly `n_vertices` vertices (points set, no edges
// or faces). faces[f] are face f's mesh vertices; side i runs from
// faces[f][i] to faces[f][(i+1)%3]. joined[3f+i] is 3g+j when side i of f
// and side j of face g are the one edge between them (so joined is
// symmetric and side j of g runs the other way), else kNotJoined.
// `n_edges` is the number of edges that makes: one per joined pair plus one
// per side not joined.
//
// Precondition for success: every vertex ends up manifold and no pair of
// unjoined sides joins the same two vertices (intake guarantees this when
// the input has no non-manifold edge and no orientation cut). Returns false,
// with `mesh` back to its vertices only, whenever one face would have made
// add_face do anything else (refuse the face, or relink a patch where
// OpenMesh versions disagree on how): the caller then adds the faces with
// add_face itself. Faces in any order are fine (patches are relinked as
// add_face relinks them).
//
// `joined` is used as scratch and left unspecified.
//
// Cost: O(n), a few array reads and writes per halfedge, no allocation
// beyond the mesh's own arrays.
inline constexpr uint32_t kNotJoined = 0xffffffffu;
bool BuildTriMeshConnectivity(const std::vector<std::array<uint32_t, 3>>& faces,
                              std::vector<uint32_t>& joined, size_t n_edges,
                              TriMesh& mesh);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TRI_MESH_BUILDER_H_
