#ifndef RIDGELINE_CORE_TURNED_SECTORS_H_
#define RIDGELINE_CORE_TURNED_SECTORS_H_

#include <array>
#include <vector>

#include "core/curve_breaking.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Turned sectors: Ridgeline's rule that an end where the grown curve turns
// sharply, at a vertex of flat sectors one of whose creases is shallow, is a
// corner on the geometry's own evidence (docs/DETECTOR.md, "Filtration and
// breaking"; DetectOptions::Rules::turned_sectors).
//
// Why. A louvre lanced in a sheet (tests/data/cad_holdout12,
// louvred_panel) ends in a wall across the opening: at each foot of that
// wall the sheet's underside, the wall and the hood's underside meet, two
// 90-degree creases (the wall's foot and the hood's edge, one mesh edge
// each) and the 25-degree line where the hood leaves the sheet. The
// outline of the wall folds back there by 155 degrees. The vertex is a
// corner of three planes, its defect the spherical excess of 25, 90 and 90
// (25 degrees): not strong (80), no turn corner (40 of defect asked),
// neither trihedral (the 25 is under theta_u) nor a sector corner (under
// kSectorCreaseMinDeg); each 90-degree line then had a weak end, and one
// mesh edge is short: the louvre's far end was lost, the wall and the
// hood's side one patch.
//
// kSectorCreaseMinDeg keeps a fillet's facets out of the sector count: a
// facet line of a round that ends on a face's outline makes three flat
// sectors too (the face and the two facets beside the line), with a defect
// that is their excess. But the outline there bends only by about the
// facet's own fold (an outline follows the round's profile), where this
// corner's outline turns by theta_u or more. So with that turn the floor
// comes down to crisp's kCrispMinDeg; every other test of IsSectorCorner
// stands (flat sectors, no two creases going on straight, a defect of at
// least `angle_defect_lower_rad` that is the area of the sectors' normals'
// polygon).
//
// `turned[i]` says which ends of `pieces[i]` (front, back) the grown curve
// turned at by theta_u of the edge-angle group (Subcurve::corner_front /
// corner_back as BreakAtStrongVertices set them, before the turn-corner
// rule's defect test). An open piece whose every edge is theta_u-strong
// (`face_angle_upper_rad`, by `crease_angle`) gets such an end marked a
// corner when it is a sector corner with that floor. Other arguments as for
// IsSectorCorner. O(pieces * (length + valence)).
void MarkTurnedSectorCorners(const TriMesh& mesh,
                             const std::vector<double>& crease_angle,
                             const std::vector<double>& face_angle,
                             const std::vector<OpenMesh::Vec3d>& face_normal,
                             double face_angle_upper_rad,
                             const std::vector<double>& angle_defect,
                             double angle_defect_lower_rad,
                             const std::vector<std::array<bool, 2>>& turned,
                             std::vector<Subcurve>& pieces);

// Which ends of each piece are corners now (front, back): what
// MarkTurnedSectorCorners is given, read before the turn-corner rule.
// O(pieces).
std::vector<std::array<bool, 2>> CornerEnds(
    const std::vector<Subcurve>& pieces);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TURNED_SECTORS_H_
