#ifndef RIDGELINE_CORE_PIECE_SPANS_H_
#define RIDGELINE_CORE_PIECE_SPANS_H_

#include <vector>

#include "core/curve_breaking.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// A piece's size for short-falseness that a 1-to-4 split leaves as it was
// (rule `piece_spans`, docs/DETECTOR.md, "Filtration and breaking"). A
// split puts a line point (core/straight_lines.h) in the middle of every
// bent edge, so a piece's edge count doubles while the surface stays the
// same; counted past line points, the halves are one span again, as many
// as the unsplit mesh gave the piece edges. `face_angle` is
// MeshMeasures::face_angle, the angle line points are found by.

// The number of `s`'s spans: its edges, where an inner vertex of `s` that
// is a line point along `s` (its two line edges are `s`'s edges there)
// joins the two into one. A closed piece counts its start vertex too.
// O(length of s * valence).
int PieceSpans(const TriMesh& mesh, const std::vector<double>& face_angle,
               const Subcurve& s);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_PIECE_SPANS_H_
