#ifndef RIDGELINE_CORE_SECTOR_CORNERS_H_
#define RIDGELINE_CORE_SECTOR_CORNERS_H_

#include <vector>

#include "core/angles.h"
#include "core/curve_breaking.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Sector corners: Ridgeline's rule that an end where three or more
// creases, some of them shallower than theta_u, meet as flat sectors is a
// corner on the geometry's own evidence (docs/DETECTOR.md, "Filtration and
// breaking"; DetectOptions::Rules::sector_corners). It widens the
// trihedral rule (core/trihedral_corners.h), which asks exactly three
// creases of theta_u or more.
//
// Why. A block chamfered at 45 degrees on every edge has a small
// triangular facet at each corner: every corner vertex meets two 45-degree
// chamfer lines and two 35.3-degree edges of that triangle, with 30
// degrees of defect (the box corner's 90 shared by three vertices). A CAD
// export puts one mesh edge on each chamfer line, so every line is a piece
// of one edge between two such vertices: not strong in defect (30 against
// the paper's 80, and its neighbours have as much), not a turn corner (30
// against twice theta_l), not trihedral (four creases, two below
// theta_u); every chamfer line was short-false and the whole chamfer
// network was lost.
//
// The evidence is the trihedral rule's, for any number of creases. By
// Gauss-Bonnet |d| is the area of the spherical polygon the face normals
// trace; where k creases meet as k flat sectors, that polygon is the one
// whose corners are the k sectors' normals, and its area (summed as a fan
// of spherical triangles, signed, so a saddle's folds count) is |d|. A
// corner of a model of planar faces is such a vertex; on a smooth or noisy
// surface edges meeting carry curvature in the sectors between them too.
// A crease here is an edge of crease angle (`crease_angle`: smooth-turning
// facet lines read 0) of kSectorCreaseMinDeg or more: a chamfer is 30-60
// degrees, a fillet's facets fold by 8-30. An end v is a sector corner
// when: v is not on the boundary; 3 to kSectorMaxCreases edges at v are
// creases, none folding back by kSectorFoldMaxDeg or more (two facets
// folded onto each other are a fin or an overlap of the mesh, and their
// normals trace no polygon: crank.off has such folds of 180 degrees at
// slivers 1e-6 long, where the rule kept 5 stray edges); at least one other
// edge meets v and the other edges turn together (true face angles,
// `face_angle`) by at most 1 / kTrihedralSectorRatio of the weakest crease; no
// two creases go on straight through v (each pair turns by kTrihedralMinTurnDeg
// or more); |d(v)| is at least `angle_defect_lower_rad`; and |d(v)| is within
// kTrihedralDefectTolerance (relatively) of the area of the polygon of
// the sectors' normals (`face_normal`, MeshMeasures::face_normal, summed
// over each sector's faces). O(valence), at most kSectorMaxCreases
// creases read. `crease_min_rad`: the crease floor, kSectorCreaseMinDeg
// unless a caller has other evidence against a fillet's facets
// (core/turned_sectors.h).
inline constexpr double kSectorCreaseMinDeg = 30.0;
inline constexpr int kSectorMaxCreases = 6;
inline constexpr double kSectorFoldMaxDeg = 150.0;
bool IsSectorCorner(const TriMesh& mesh,
                    const std::vector<double>& crease_angle,
                    const std::vector<double>& face_angle,
                    const std::vector<OpenMesh::Vec3d>& face_normal,
                    const std::vector<double>& angle_defect,
                    double angle_defect_lower_rad, int v,
                    double crease_min_rad = kSectorCreaseMinDeg * kRadPerDeg);

// The signed area of the spherical polygon with unit corners `n` in order
// (a fan of spherical triangles from n[0]; positive when counterclockwise
// seen from outside). 0 for fewer than three corners. O(n).
double SphericalPolygonArea(const std::vector<OpenMesh::Vec3d>& n);

// Marks an open piece's end as a corner (Subcurve::corner_front /
// corner_back) when it is a sector corner and every edge of the piece is a
// crease of `face_angle_upper_rad` (theta_u) or more, as the trihedral
// rule marks them (a chamfer line one mesh edge long is crisp along its
// whole length). Other arguments as for IsSectorCorner.
// O(pieces * (length + valence)).
void MarkSectorCorners(const TriMesh& mesh,
                       const std::vector<double>& crease_angle,
                       const std::vector<double>& face_angle,
                       const std::vector<OpenMesh::Vec3d>& face_normal,
                       double face_angle_upper_rad,
                       const std::vector<double>& angle_defect,
                       double angle_defect_lower_rad,
                       std::vector<Subcurve>& pieces);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_SECTOR_CORNERS_H_
