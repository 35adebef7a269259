#ifndef RIDGELINE_CORE_EDGE_CONTRAST_H_
#define RIDGELINE_CORE_EDGE_CONTRAST_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/line_smoothing.h"
#include "core/measures.h"
#include "core/stop_token.h"
#include "core/tri_mesh.h"
#include "core/url_thresholds.h"

namespace ridgeline {

// How an edge's face angle compares with the edges *across* it: Ridgeline's
// addition to the paper, used with DetectOptions::adaptive_rules (the paper
// judges an edge only against the edges continuing a curve through its
// ends, never against its parallel neighbours; docs/DETECTOR.md, "Edge
// contrast").
//
// Across neighbours of e on the side of face f: the edges of f other than
// e and the edges at f's vertex opposite e (unless it is a hub of valence
// above kMaxScanValence; when that vertex is a line point, straight_lines.h,
// also the edges at the ends of its line farther from e: the vertices of the
// face as the geometry has it, however often it was split), and beyond a
// flat band: the section of the
// surface by the plane through e's midpoint normal to e is walked from e
// across f and on, up to kMaxBandFaces faces, to the first edge that bends
// and might speak for the side. On clean ground the walk crosses every edge
// flatter than kFlatBandFraction of A(e) (it could neither spoil e's
// contrast nor be similar to e) and every edge that is not within
// kAcrossMaxDeg of parallel to e and bends less than e (a slightly twisted
// quad's diagonal); on a noisy edge (LocalNoise) it crosses only edges
// flatter than that and than kFlatBandMaxDeg, and stops at any other. Of
// the edges found within kAcrossMaxDeg of parallel to e, the one of
// largest face angle speaks for that side (none: that side is flat). So a
// facet line is judged against the next facet line whether the band
// between them is one strip of two triangles, a fan of slivers or the same
// strip split 1-to-4 (a flat line, or a twisted diagonal's halves,
// between). A side's width: the distance from e's line to the neighbour,
// or as far as the side was seen flat.
//
// Smooth-turning. A crease concentrates the turning of the normal in one
// edge; a cylinder, cone or fillet cut into a few facets turns it in equal
// steps over bands of equal width, so each facet edge has across it, on
// each side, a parallel edge of about the same face angle bending the same
// way, one band away. An edge is a run's middle when it has such a similar
// neighbour on both sides and the two bands' widths are within
// kBandWidthRatio of each other: a chamfer line has the narrow chamfer on
// one side and a whole flat face on the other, whose far side may well be
// a parallel chamfer of the same angle (a plate chamfered all round). A
// middle steeper than kOpenRunMaxDeg (a faceting finer than any CAD export
// makes at 20 degrees of deflection) must also be a strip, its straight
// line (steep candidates continuing each other within kAlongMaxDeg) at
// least kStripAspect times as long as its wider band, and one of three
// strip middles in a row across: a ring's outer chamfer, narrow top and
// inner chamfer are four 45-degree lines with only two middles, a coarse
// hexagonal cylinder has nothing but middles, a hexagonal nut's corners
// are shorter than its faces are wide. Smooth-turning edges are the steady
// middles and the similar neighbours of steady middles (a run's ends).
// With trough_middles, a clean middle folding at most 1 / kTroughRatio of
// each like neighbour is none (trough_middles.h): a turned part's chamfer.
// Similar: face angles within a factor kSimilarRatio, both below
// kSmoothMaxDeg (a box's 90-degree edges are never taken for a 4-sided
// cylinder), same convexity. Runs of two are kept: a chamfer between two
// planes is two parallel edges and is real.
//
// Crisp (shallow creases: a 10-25 degree chamfer is never theta_u-strong,
// so the paper never seeds it). An edge with m <= A(e) < theta_u is crisp
// when neither side turns more than A(e) / r (r = the face-angle ratio)
// unless that side's neighbour is theta_u-strong itself (the other edge of
// a one-facet chamfer) or lies more than kBandWidthRatio times as far as
// the other side reaches (a like chamfer across the whole top face). Noise
// and the irregular facets of a smooth curved surface have neighbours of
// comparable angle close by and are mostly not crisp; the floor is
// kCrispMinDeg, and on a noisy edge (LocalNoise) kNoisyCrispMinDeg (with
// ContrastRules::noise_scaled_floor NoiseScaledCrispFloor, between
// kCrispMinDeg and kNoisyCrispMinDeg by the noise's amplitude) and at
// least kCrispNoiseFactor times the median angle at either end
// (LocalNoiseLevel), so that noise's chance crisp edges are not taken for
// creases (on clean ground that level would be the feature edges' own: at
// a chamfered box's corner every edge is a feature). And a crisp edge goes
// on as a line: at one end within kAlongMaxDeg of straight into an edge of
// similar face angle, or at both ends, each so or turning by at most
// kCornerTurnMaxDeg into an edge of similar face angle that stands out
// (passes the contrast test) too; an end at a hub of valence above
// kMaxScanValence counts as so turning, unscanned. The ends are those of the
// edge's straight line through line points (straight_lines.h): an edge split
// 1-to-4 goes straight on into its own other half, which says nothing about
// the crease. Inside its line an edge goes on when the line is a strip, at
// least kLineStripAspect times as long as the wider band that ends at a
// neighbour (a side flat as far as it was seen bounds none); a shorter line
// must go on where it ends, as a single edge must. A crease is a
// line, turning at the part's corners and along coarse circles, where the stray
// facet edges of an irregularly cut small cylinder (abc_00007974_5) and the
// facet edges of a thread's flank, zig-zagging in pairs, are not. Or, with
// `framed_creases` (DetectOptions::Rules::framed_creases), it is framed by
// its faces: on both sides a theta_u-strong neighbour across flat ground, at
// least kFramedAspect times as far as its straight line is long. That is
// where two broad planar faces bounded by real creases meet, wherever the
// line ends: a rib's 35-degree toe on a plate, 7 long between the rib's
// fillet mitres, which it meets at an acute angle, with 16 and 42 of flat
// face beside it. Judged on the straight line, so whole and split alike.
struct EdgeContrast {
  std::vector<int> smooth_turning;  // Smooth-turning edge indices, ascending.
  std::vector<int> crisp;           // Crisp edge indices, ascending.
  // Edges between two broad flats (broad_flats.h; ContrastRules::
  // broad_flats), ascending.
  std::vector<int> between_flats;
  // Edges of ended lines both of whose sides explain none of their turning
  // (crease_lines.h, sheet bends; ContrastRules::sheet_bends), ascending.
  std::vector<int> sheet_bends;
  // The edges judged at all, ascending: crease angle in [theta_l, pi) when
  // judged. Later stages that take only edges of theta_l or more (chord
  // flats, inscribed cylinders) read them from here instead of scanning
  // every edge again: on a clean 1M-triangle mesh a few thousand edges
  // against 1.5M.
  std::vector<int> judged;
};

inline constexpr double kAcrossMaxDeg = 40.0;
inline constexpr double kSimilarRatio = 2.0;
inline constexpr double kBandWidthRatio = 3.0;
inline constexpr double kOpenRunMaxDeg = 32.0;
inline constexpr double kSmoothMaxDeg = 72.0;
inline constexpr double kCrispMinDeg = 8.0;
inline constexpr double kAlongMaxDeg = 20.0;
// A right angle (a box's corner), with room for rounding.
inline constexpr double kCornerTurnMaxDeg = 91.0;
inline constexpr double kCrispNoiseFactor = 2.5;
inline constexpr double kFlatBandFraction = 0.25;
inline constexpr double kFlatBandMaxDeg = 1.0;
inline constexpr int kMaxBandFaces = 64;
inline constexpr int kMaxScanValence = 16;
inline constexpr double kStripAspect = 1.0;
inline constexpr double kLineStripAspect = 2.0;
// Measured, not derived: the ribbed bracket's toe reads 2.3; a threaded
// hole's 8-9 degree flank facets between their crests (counter.unitsmm) read
// framed below 1 (45 of them at 0.75, 192 at 0.5).
inline constexpr double kFramedAspect = 1.5;
// A band this many times as wide as the edge's straight line is long is no
// facet of a smooth surface beside that line (FarAcrossPlane): kBandWidthRatio,
// the width rule's own factor, read against the line instead of the other band.
inline constexpr double kFarRimAspect = kBandWidthRatio;

// Only edges with theta_l <= A(e) are examined; boundary edges never are.
// `angle` (by edge index) is the crease angle the detector works with:
// MeshMeasures::face_angle, or on a noisy mesh LineAverage::crease_angle
// (line_smoothing.h); "face angle" above means it. `convexity` (by edge index;
// null: from the geometry, EdgeConvexity) is the sign each edge bends by: on a
// noisy edge the raw sign of a 5-degree facet edge is a coin toss, and the sign
// of its line average (LineAverage::convexity) is not. `noisy_edge` (by edge
// index; null: none) is LocalNoise::noisy_edge. `rules`: which Ridgeline rules
// apply (ContrastRules).
// Errors: Cancelled / DeadlineExceeded from `stop`. Cost: an O(n) scan; per
// examined edge, the across search is bounded (kMaxScanValence edges,
// kMaxBandFaces faces), IsLine scans at most kMaxScanValence edges an end
// (so a hub's spokes cost O(valence) together, not O(valence^2)), and the
// noisy crisp floor is O(valence) at each vertex the first time it is asked
// (NoiseLevels keeps each vertex's level), so again a hub's spokes cost
// O(valence) together; a sort of the steep candidates. With
// `rules.crease_lines`, the edges on crease lines (crease_lines.h) are crisp
// too, and not smooth-turning. With `rules.broad_flats`, so are the
// contenders and smooth-turning edges between two broad flats
// (broad_flats.h); the contenders among them are crisp.
// The Ridgeline rules edge contrast applies besides the paper's reading
// (DetectOptions::Rules fields of the same names).
struct ContrastRules {
  bool framed_creases = true;  // Crisp, above.
  bool crease_lines = false;   // crease_lines.h
  bool broad_flats = false;    // broad_flats.h
  // A theta_u-strong neighbour excuses crisp's contrast only when it does
  // not meet the edge (SharesVertex): the other line of a one-facet
  // chamfer lies across the facet, while a facet line of a narrow band
  // between two sharp creases (a groove's bottom meshed one triangle
  // wide) has, as the edges of its own faces, the creases it runs between.
  bool apart_strong_neighbours = false;
  // A face along the edge (its other edge the edge's line going on, as in a
  // disk fanned from its boundary) shows no across neighbour
  // (edge_across.h, along_faces).
  bool along_faces = false;
  // On a noisy edge the fixed floor kNoisyCrispMinDeg comes down with the
  // noise's amplitude around the edge (noise_amplitude.h): the 5% rules
  // lost at 1% what a threshold finds.
  bool noise_scaled_floor = false;
  // A rival across a band at least kFarRimAspect times as wide as the
  // edge's straight line is long does not count against it when the other
  // side's neighbour is a theta_u-strong crease apart from it (FarAcrossPlane).
  bool far_rims = false;
  // A like edge across a wide band that is the edge's own curve going
  // round (a small disk's far side) makes no smooth-turning run (OnOwnRim,
  // disk_rims.h).
  bool disk_rims = false;
  // On noisy ground, a contender whose surface turns its way on both sides
  // over the next two parallel lines is a facet line, not crisp
  // (turning_sides.h).
  bool turning_sides = false;
  // With crease_lines: short straight crease lines whose ends lie on
  // theta_u-strong creases (crease_lines.h, ended lines).
  bool ended_lines = false;
  // With ended_lines: unlike sides count 0 (crease_lines.h, UnlikeSides).
  bool unlike_sides = false;
  // With ended_lines: an edge with flats up to features on both sides
  // neither makes nor breaks its line (crease_lines.h, flanked edges).
  bool flanked_edges = false;
  // With ended_lines: their edges with nothing beside them that explains
  // their turning are listed in EdgeContrast::sheet_bends.
  bool sheet_bends = false;
  // With ended_lines: both lines of a chamfer one band wide between a flat
  // up to a crease and a bend going back are beside a flat
  // (chamfer_bands.h).
  bool chamfer_bands = false;
  // With chamfer_bands: a raised or sunk band whose flanks both go back to
  // quiet ground is a chamfer band too (chamfer_bands.h, bead bands).
  bool bead_bands = false;
  // With ended_lines: a sheet bend meeting another at its end is not asked
  // to be sharper than it (crease_lines.h, sheet corners).
  bool sheet_corners = false;
  // With sheet_bends: a drafted wall's floor line, across from a rim that
  // is a sheet bend, is crisp (step_floors.h).
  bool step_floors = false;
  // Smooth-turning edges folding and standing off their chords far beyond
  // the mesh's own facet lines are prism corners (overfolded_runs.h).
  bool overfolded_runs = false;
  // Smooth-turning edges on a curved line folding and standing off their
  // chords far beyond the line's own steps along are bent prisms' corners
  // (bent_runs.h).
  bool bent_runs = false;
  // A clean middle flatter than both its like neighbours is a chamfer's
  // line, no run's middle (trough_middles.h).
  bool trough_middles = false;
  // A run's end folding far more than a tangent line of the round beside
  // it can is a crease, and no like neighbour of the run (tangent_ends.h).
  bool tangent_ends = false;
};

// Do edges e and other have an end in common? The ends are those of their
// straight lines through line points (LineEndArriving, by `face_angle`):
// split 1-to-4, the half of e that does not touch the crease still belongs
// to a line that does, and is judged as the whole edge was.
bool SharesVertex(const TriMesh& mesh, const std::vector<double>& face_angle,
                  int e, int other);

// `among` (ascending; null: every edge) are the edges that may be judged:
// it must hold every edge of `angle` in [theta_l, pi), as
// LocalNoise::not_flat does when `angle` is its face angles and theta_l is
// at least kNoiseFlatDeg.
absl::StatusOr<EdgeContrast> ClassifyEdgeContrast(
    const TriMesh& mesh, const MeshMeasures& measures,
    const std::vector<double>& angle, const UrlThresholds& face,
    const StopToken* stop = nullptr,
    const std::vector<int8_t>* convexity = nullptr,
    const std::vector<uint8_t>* noisy_edge = nullptr,
    const ContrastRules& rules = {}, const std::vector<int>* among = nullptr);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_EDGE_CONTRAST_H_
