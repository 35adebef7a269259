#include "core/corner_stops.h"

namespace ridgeline {

bool StopsAtCorner(const TriMesh& mesh, const std::vector<double>& crease,
                   double upper_rad, TriMesh::HalfedgeHandle arriving,
                   TriMesh::HalfedgeHandle leaving) {
  const int e = mesh.edge_handle(arriving).idx();
  const int g = mesh.edge_handle(leaving).idx();
  // Cheap tests first: only a weak step after a strong edge is judged.
  if (crease[g] >= upper_rad || !(crease[e] >= upper_rad)) return false;
  for (auto h : mesh.voh_range(mesh.to_vertex_handle(arriving))) {
    const int f = mesh.edge_handle(h).idx();
    if (f != e && f != g && crease[f] >= upper_rad) return true;
  }
  return false;
}

}  // namespace ridgeline
