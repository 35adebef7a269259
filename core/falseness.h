#ifndef RIDGELINE_CORE_FALSENESS_H_
#define RIDGELINE_CORE_FALSENESS_H_

#include <cstdint>
#include <vector>

#include "core/curve_breaking.h"
#include "core/tri_mesh.h"
#include "core/vertex_strength.h"

namespace ridgeline {

// The filtration rules for false strong subcurves (docs/DETECTOR.md,
// "Definitions"; the paper's "Filtration Rules"). `known` is by vertex index: 1
// for a vertex on an edge already asserted as a feature.

// Short-falseness: with b the number of the ends p, q not strong in angle
// defect and l = `short_length_edges`, s is false if p or q is not a known
// feature and s has fewer than b * l edges. A closed subcurve has no ends
// and is never short-false. O(1) plus two defect tests.
//
// Departure from the paper (docs/DETECTOR.md, "Filtration and
// breaking"): an end that is a corner on the curves' own
// evidence (Subcurve::corner_front / corner_back: the grown curve turned by
// at least theta_u there, or three pieces meet there) counts as strong too.
// The paper only asks the angle defect, but a corner where a short ridge
// meets others at a saddle (|d| of 60-70 degrees on real CAD parts, or a
// noisy 90-degree box corner at 76) is weak in defect while the curve's own
// 90-degree turn says plainly that it is a corner; without this, every
// ridge shorter than 2 l edges between such corners is lost.
// `corner_ends_strong` false gives the paper's rule.
//
// Departure (rule `short_by_length`, docs/DETECTOR.md, "Filtration and
// breaking"): `length_in_edges`, when positive, is s's size in edges in
// place of its edge count (0: count edges only): the caller's larger of
// its edge count and its length in units of the mesh's median edge length
// (PieceLengthInEdges), or its count in spans (core/piece_spans.h). l edges
// stands for l samples of the surface; a CAD tessellator resolves a
// straight crease with a few long edges (a 120 mm chamfer line in 6
// edges of 13-20 mm), which a count calls short though the line spans
// many times the mesh's spacing.
bool IsShortFalse(const Subcurve& s, const std::vector<uint8_t>& known,
                  AngleDefectStrength& defect_strength, int short_length_edges,
                  bool corner_ends_strong = true, double length_in_edges = 0);

// The median length of `mesh`'s edges (0 for a mesh without edges): the
// unit PieceLengthInEdges measures in. O(m).
double MedianEdgeLength(const TriMesh& mesh);

// MedianEdgeLength(mesh), worked out on the first Get() only: it reads
// every edge (a tenth of the measures pass on a clean 1M-triangle mesh),
// and a detection whose pieces are all long never needs it. `mesh` must
// outlive it.
class MedianEdgeLengthOnce {
 public:
  explicit MedianEdgeLengthOnce(const TriMesh& mesh) : mesh_(mesh) {}
  double Get() {
    if (!known_) value_ = MedianEdgeLength(mesh_);
    known_ = true;
    return value_;
  }

 private:
  const TriMesh& mesh_;
  bool known_ = false;
  double value_ = 0;
};

// The length of `s` divided by `unit` (0 when `unit` is not positive).
// O(length of s).
double PieceLengthInEdges(const TriMesh& mesh, const Subcurve& s, double unit);

// The size of `s` in samples of the mesh (rule edge_samples,
// docs/DETECTOR.md, "Filtration and breaking"): each edge counts as one
// sample or as its length in `unit` (the median edge), whichever is more.
// It is at least both the edge count and PieceLengthInEdges. Why edge by
// edge: a piece that mixes a mitre's short edges with a long straight
// line (a rib's 37 mm slope edge between two 5-edge fillet mitres of
// 0.4-0.9 mm) is neither as short as its 11 edges nor as its 11.6 median
// lengths; its line alone spans ten of the mesh's samples, and each mitre
// edge is a sample of its own. A piece made of the mesh's own edges (noise,
// a facet line) reads as before: count and length agree edge by edge.
// 0 when `unit` is not positive. O(length of s).
double PieceSamples(const TriMesh& mesh, const Subcurve& s, double unit);

// Long-falseness: s is false if neither end is strong in angle defect nor a
// known feature, and every vertex of s is a known feature or adjacent (by an
// edge) to one. A closed subcurve has no ends, so only the second condition
// applies.
//
// Departure from the paper (docs/DETECTOR.md, "Filtration and
// breaking"): s is kept all the same when it is about as
// strong as the known features beside it (mean face angle at least
// kParallelStrengthRatio times theirs). The rule exists to delete the
// weaker of two parallel curves (boundary layers beside a ridge); two
// equally sharp parallel ridges are a thin wall or a thin rib (the rims at
// both ends of a hole through a plate one facet thick, a tray's walls), and
// both are real. `face_angle` is MeshMeasures::face_angle, `feature` the
// asserted edges by edge index; an empty `feature` gives the paper's rule.
// Nor is s long-false when its weakest edge's face angle is at least
// kUniformCreaseDeg: a curve crisp along its whole length is a crease
// however much sharper the curve beside it is (a 45-degree chamfer or
// countersink circle one row of triangles from a 90-degree edge, as CAD
// meshers make them); the ratio alone reads 44.8 beside 90 as a boundary
// layer. O(length * valence^2).
inline constexpr double kParallelStrengthRatio = 0.5;
inline constexpr double kUniformCreaseDeg = 35.0;
// Nor, with `crisp` (by edge index: EdgeContrast::crisp as flags; empty:
// the rule off, DetectOptions::Rules::crisp_curves), when every edge is
// crisp or of kUniformCreaseDeg or more: a crisp edge stands out by the
// face-angle ratio from its parallel neighbours but theta_u-strong ones, so
// a curve of such edges is a shallow crease on its own evidence (a nut's
// 30-degree chamfer circle, 27 degrees in the mesh, one strip from its
// 60-degree arcs and one fan from the bore's rim), where a boundary layer
// fades into further weak edges beside it and is not crisp.
// With `line_angle` (MeshMeasures::face_angle; null: the rule off,
// DetectOptions::Rules::near_past_lines), nearness is read past line points
// (core/straight_lines.h): a vertex is next to a known one also along a
// straight line of line points, and a line point s runs through along its
// line is judged by its line's ends. A 1-to-4 split puts a line point in
// every bent edge, two edges from the known vertex beyond it, and without
// this a boundary layer a row of triangles from a known curve stopped
// being long-false when split (crank.off: a 40-edge facet arc).
bool IsLongFalse(const TriMesh& mesh, const Subcurve& s,
                 const std::vector<uint8_t>& known,
                 AngleDefectStrength& defect_strength,
                 const std::vector<double>& face_angle,
                 const std::vector<uint8_t>& feature,
                 const std::vector<uint8_t>& crisp = {},
                 const std::vector<double>* line_angle = nullptr);

// A rung: a piece of at most kMaxRungEdges edges across the narrow band
// between two known curves, which it joins in their middles: each end has
// exactly two known feature edges (`feature`), going on through it turning
// by at most kRungMaxThroughDeg, and s leaves them at kRungMinAcrossDeg or
// more on both sides; and s is weak beside them (mean face angle below
// kParallelStrengthRatio times theirs). The paper keeps any piece between
// two known features, but such a piece is no crease of the CAD model: it
// is a facet edge across a narrow twisted band (a thread's crest between
// its two flank creases), and it turns two smooth creases into chains of
// junctions. A real crease that ends on another ends at a corner of it,
// or is about as sharp. The detector drops rungs as it drops long-false
// pieces (DetectOptions::Rules::rungs). `face_angle` as for IsLongFalse;
// an empty `feature` gives false. Nor is a piece whose every edge is
// flagged in `between_planes` (null: none): it lies between two planes of
// the part, a crease wherever it ends: between two broad flats
// (broad_flats.h; a knob's 22.5-degree line between two flats, one mesh
// edge from its skirt to its top cone), a sheet bend (crease_lines.h; a
// joggled strap's 15-degree bend, one edge from one side outline to the
// other, between a face and the ramp whose far bend goes back), or a chord
// flat's line (chord_flats.h), which meets the flat's end face where the
// face's outline turns by about the line's own fold (a flat run out through
// a shaft's end: 26 degrees, under kRungMaxThroughDeg).
// O(length + valence).
inline constexpr int kMaxRungEdges = 3;
inline constexpr double kRungMaxThroughDeg = 30.0;
inline constexpr double kRungMinAcrossDeg = 45.0;
bool IsRung(const TriMesh& mesh, const Subcurve& s,
            const std::vector<double>& face_angle,
            const std::vector<uint8_t>& feature,
            const std::vector<uint8_t>* between_planes = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_FALSENESS_H_
