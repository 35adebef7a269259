#ifndef RIDGELINE_CORE_TRIHEDRAL_CORNERS_H_
#define RIDGELINE_CORE_TRIHEDRAL_CORNERS_H_

#include <vector>

#include "core/curve_breaking.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Trihedral corners: Ridgeline's rule that an end where three creases meet
// as three flat sectors is a corner on the geometry's own evidence
// (docs/DETECTOR.md, "Filtration and breaking";
// DetectOptions::Rules::trihedral_corners). The paper asks the angle
// defect alone (strong from theta_u = 80 degrees, or relatively), and the
// turn-corner rule a turn of theta_u with twice theta_l of defect; a hex
// nut's chamfer corners have neither: two 60-degree arcs and a 60-degree
// side edge meet there with 37.8 degrees of defect, the arcs turn 65
// degrees into each other, and every arc and side edge between two such
// corners is dropped as short-false.
//
// Why the geometry vouches for such a corner. Gauss-Bonnet: the angle
// defect of a vertex is the area of the spherical polygon its face
// normals trace. Where three flat sectors meet along three creases of
// face angles a, b, c, that polygon is the spherical triangle with sides
// a, b, c, so |d| is its spherical excess E(a, b, c), whether the corner
// is convex or a saddle (a notch's root). A corner of the CAD model is
// such a vertex (its faces are planes, or cylinders and cones, which add
// little); on a smooth or noisy surface three strong edges meeting carry
// curvature in the sectors between them too, and |d| is not E.
// Three triangles are always three flat sectors, so the evidence is in the
// other edges at v: there must be one, and they must turn little, together
// at most 1 / kTrihedralSectorRatio of the weakest crease (a cone's facet
// lines between a nut's arcs turn 3-8 degrees; an organic surface's
// sectors bend as much as its creases).
// An end v is a trihedral corner when exactly three edges at v have a
// crease angle of `face_angle_upper_rad` (theta_u) or more, the other edges
// are as above, no two of the three
// go on straight through v (every pair turns by kTrihedralMinTurnDeg or
// more: a crease passing a facet edge is no corner), |d(v)| is at least
// `angle_defect_lower_rad` (theta_l), the three face angles make a
// spherical triangle, and |d(v)| is within kTrihedralDefectTolerance of
// its excess (relatively). `crease_angle` is the angle the curves see,
// `face_angle` MeshMeasures::face_angle, `angle_defect`
// MeshMeasures::angle_defect. O(valence).
//
// With `far_sectors` (DetectOptions::Rules::three_edge_corners), a vertex
// of valence three (no other edge at v) is not refused: its evidence is
// taken one ring further, from each sector triangle's far edge (the edge
// opposite v), which must turn little as the other edges must, together
// at most 1 / kTrihedralSectorRatio of the weakest crease; a far edge on the
// boundary refuses the corner. Three flat triangles prove nothing, but
// three triangles each continued flat by the triangle beyond them are
// three flat sectors as a fan's are. A tessellator that puts one triangle
// in each sector at a model corner makes this vertex (5 of a hex bolt's 6
// chamfer corners: defect 37.1 degrees, the excess of 66.6 / 60 / 66.6); a
// smooth or noisy surface bends across the far edges as across the creases.
//
// The defect floor (`angle_defect_lower_rad`) is theta_l in the paper's
// spirit, but the excess test is the evidence, and it stays sharp well
// below 20 degrees (|d| within 20% of E, every crease theta_u-strong, the
// sectors flat): with DetectOptions::Rules::small_defect_corners the
// caller passes kSmallCornerDefectDeg (the crisp floor, as the corner
// connectors ask) when it is lower. A 1 mm 45-degree chamfer on a gusset's
// 45-degree slope meets the slope's ends with creases of 60 / 45 / 45
// degrees and |d| = E = 19.47 (tests/data/cad_holdout4, gusseted_angle:
// every gusset's chamfer ends, slope ends and foot lines were short-false,
// 32 edges per mesh); a 40-degree threshold keeps them all.
inline constexpr double kSmallCornerDefectDeg = 8.0;
inline constexpr double kTrihedralMinTurnDeg = 30.0;
inline constexpr double kTrihedralDefectTolerance = 0.2;
inline constexpr double kTrihedralSectorRatio = 4.0;
bool IsTrihedralCorner(const TriMesh& mesh,
                       const std::vector<double>& crease_angle,
                       const std::vector<double>& face_angle,
                       double face_angle_upper_rad,
                       const std::vector<double>& angle_defect,
                       double angle_defect_lower_rad, int v,
                       bool far_sectors = false);

// The spherical excess (area) of the spherical triangle with sides a, b, c
// (radians), by L'Huilier's formula, or a negative value when no such
// triangle exists (a side of pi or more, or one at least the other two
// together). O(1).
double SphericalExcess(double a, double b, double c);

// Marks the ends of every open piece crisp along its whole length (each
// edge a crease of `upper_rad` or more) for which `is_corner(vertex)` holds
// as corners (Subcurve::corner_front / corner_back), leaving ends already
// marked alone: the corner rules differ only in their vertex test.
// O(pieces * length) plus the tests.
template <typename IsCorner>
void MarkCrispPieceCorners(const std::vector<double>& crease_angle,
                           double upper_rad, std::vector<Subcurve>& pieces,
                           IsCorner is_corner) {
  for (Subcurve& s : pieces) {
    if (s.closed) continue;
    bool crisp = true;
    for (int e : s.edges) crisp = crisp && crease_angle[e] >= upper_rad;
    if (!crisp) continue;
    if (!s.corner_front) s.corner_front = is_corner(s.vertices.front());
    if (!s.corner_back) s.corner_back = is_corner(s.vertices.back());
  }
}

// Marks an open piece's end as a corner (Subcurve::corner_front /
// corner_back) when it is a trihedral corner and every edge of the piece is
// a crease of theta_u or more: a piece crisp along its whole length between
// corners of the model is an edge of the model however short (the nut's
// side edges are one mesh edge long). Arguments as for IsTrihedralCorner.
// O(pieces * (length + valence)).
void MarkTrihedralCorners(
    const TriMesh& mesh, const std::vector<double>& crease_angle,
    const std::vector<double>& face_angle, double face_angle_upper_rad,
    const std::vector<double>& angle_defect, double angle_defect_lower_rad,
    std::vector<Subcurve>& pieces, bool far_sectors = false);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TRIHEDRAL_CORNERS_H_
