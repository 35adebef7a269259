#ifndef RIDGELINE_CORE_BROAD_FLATS_H_
#define RIDGELINE_CORE_BROAD_FLATS_H_

#include <vector>

#include "core/measures.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Broad flats (docs/DETECTOR.md, "Edge contrast"; DetectOptions::Rules::
// broad_flats): a shallow edge between two planar faces of the part is a
// crease, however much it looks like a facet line of a coarse cylinder.
//
// A tessellation puts its vertices on the surface. A plane meets a cylinder
// or a cone in at most two lines (or a conic that no facet lies along), so
// a planar patch of a tessellated cylinder, cone or fillet, however it was
// triangulated or split, is a facet: a strip whose corners all lie on two
// lines, the facet lines bounding it. A prism's flat is a plane of the part:
// where another surface cuts it in a curve (a cone over a knob's sixteen
// flats, a chamfer cone on a hex head) the curve's vertices are corners of
// the flat off both lines, and a mesher that puts vertices inside faces
// (gmsh) makes the same corners where the flat's boundary bends. So an edge
// with a broad flat on both sides, a planar patch whose corners off the
// edge's line are not all on one line, lies between two planes: a crease,
// not smooth-turning, and crisp when shallow. What this cannot see: a prism
// whose flats are rectangles of two triangles (cut square at both ends) is
// still, corner for corner, a cylinder's facets, and stays read as one.
//
// The patch of a face: the faces reached across edges whose faces' normals
// lie within kFlatNormalDeg of its own, at most kMaxFlatFaces. A corner: a
// vertex of the patch's boundary where the boundary turns by kFlatCornerDeg
// or more (so the midpoints a 1-to-4 split adds on the boundary, and any
// vertex inside the patch, are none: the same surface gives the same
// corners however often it was split). kFlatCornerDeg is measured, not
// derived: the knob's cone cuts its flats in arcs turning 1.5 (fine), 3.0
// (typical) and 2.0 (gmsh) degrees a vertex; crank.off's polygon-modelled
// arms have narrow planar facets of a 22-degree prism whose end rims bend
// by 0.06-0.4 degrees between mesh vertices, which a lower bound (0.05) took
// for corners (5 lone edges, 12 curves more). Off the edge's line, and off the
// line of the other corners: by kFlatOffLineFraction of the patch's width (its
// farthest vertex from the edge's line).
inline constexpr double kFlatNormalDeg = 0.1;
inline constexpr double kFlatCornerDeg = 1.0;
inline constexpr double kFlatOffLineFraction = 0.1;
inline constexpr int kMaxFlatFaces = 64;

// Is the face of `h` in a broad flat (header), judged against the line of
// h's edge, its patch at most `max_faces`? Cost: O(max_faces^2) at most;
// O(1) where the face's
// neighbours are not coplanar with it (a curved surface's faces).
bool InBroadFlat(const TriMesh& mesh, const MeshMeasures& measures,
                 TriMesh::HalfedgeHandle h, int max_faces = kMaxFlatFaces);

// Of `edges` (edge indices, any order), those with a broad flat on both
// sides, ascending. Boundary edges and edges inside one flat (their faces
// coplanar) are never such.
std::vector<int> BroadFlatEdges(const TriMesh& mesh,
                                const MeshMeasures& measures,
                                const std::vector<int>& edges);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_BROAD_FLATS_H_
