// A vertex's valence compared with a bound, in time of the bound.
// OpenMesh's valence() walks the whole star: asked of a hub from each of its
// k neighbours, it costs k squared, so a stage that skips high-valence
// vertices must not find them by counting their stars in full.
#ifndef RIDGELINE_CORE_BOUNDED_VALENCE_H_
#define RIDGELINE_CORE_BOUNDED_VALENCE_H_

#include "core/tri_mesh.h"

namespace ridgeline {

// Whether v has more than `bound` outgoing halfedges; O(bound).
inline bool ValenceAbove(const TriMesh& mesh, TriMesh::VertexHandle v,
                         int bound) {
  int seen = 0;
  for (auto h : mesh.voh_range(v)) {
    (void)h;
    if (++seen > bound) return true;
  }
  return false;
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_BOUNDED_VALENCE_H_
