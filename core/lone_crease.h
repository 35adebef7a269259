#ifndef RIDGELINE_CORE_LONE_CREASE_H_
#define RIDGELINE_CORE_LONE_CREASE_H_

#include <cstdint>
#include <vector>

#include "core/curve_breaking.h"
#include "core/noisy_growing.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// A lone crease: a piece that short-falseness would count as short by its
// edges, but that is a crease by what it is (docs/DETECTOR.md, "Filtration
// and breaking"; DetectOptions::Rules::lone_creases, beside turn_corners,
// short-falseness's other departure). A CAD export puts
// one mesh edge on a straight line however long it is (a 37 mm rib edge,
// a plate's inner corner line), so counting edges says nothing of it; what
// short-falseness is there to drop, a facet line of a smooth surface cut
// into few facets, is not alone: across a narrow band beside it runs a
// parallel line of about the same angle bending the same way (the two
// 45-degree lines of a fillet cut into one facet), where a crease turns
// the normal in one edge.
//
// s (open) is a lone crease when every edge e is at least kSmoothMaxDeg
// sharp (no smooth surface is faceted that coarsely: edge_contrast.h) and
// theta_u-strong (the growing threshold at both its ends, so raised on noisy
// ground); no e lies in a face whose other two edges are theta_u-strong too
// (a single folded facet: a spike on a smooth surface, no line), unless
// that face is a sliver, a corner of at least kSliverCornerDeg (its three
// vertices nearly on one line: a mesher's fold along a crease, which 1-to-4
// subdivision leaves in place but no longer sees as one folded face); no e has
// a paired neighbour: an edge within kAcrossMaxDeg of parallel to e, of face
// angle at least A(e) / r (the face-angle ratio, as the crisp contrast test
// asks), the same convexity, in e's faces or at their vertices opposite e,
// its midpoint nearer e's line than kLoneBandAspect times the piece's length
// (a band narrow for the piece; a wall's far edge across a whole face is no
// pair), a sliver face of e aside (a fold along e's line, no band: what lies
// across it runs along the same crease; split 1-to-4, its quarters are
// slivers too, and the far vertex no longer sees across it); and another
// theta_u-strong edge meets each end of s (a crease ends where others meet
// it; an edge of a sliver of s's end edge only if the crease goes on from
// the sliver's far vertex: an isolated folded sliver is no crease).
// Shallower pieces stay to the edge count: at 35-72 degrees the corner patches
// where fillets meet and noisy pieces pass the other tests. `angle` is the
// crease angle by edge index. O(length * valence).
inline constexpr double kLoneBandAspect = 1.0;
inline constexpr double kSliverCornerDeg = 150.0;
bool IsLoneCrease(const TriMesh& mesh, const Subcurve& s,
                  const std::vector<double>& angle,
                  const GrowingThresholds& growing);

// A lone head (DetectOptions::Rules::lone_heads, with lone_creases; judged
// by the second look only, core/second_look.h): s (open, at least two
// edges, neither end on noisy ground by `growing`) starts at a known feature
// (`known`, by vertex) with an edge that is a lone crease by IsLoneCrease (so
// the edge after it is theta_u-strong where they meet), and from there its
// angle fades: no edge is sharper than the one before it by more than
// kFadeRiseDeg, and the last is under kSmoothMaxDeg. Such a piece is a sharp
// line running out into a blend: a pocket's 90-degree corner line going on into
// the mitre where the pocket's floor fillet and its wall round meet, the
// dihedral falling to zero where the mitre turns tangent
// (tests/data/cad_holdout, fillet_sizes and ribbed_bracket coarse: one
// 90-degree edge of 7.5 mm, then mitre edges of 88 to 16 degrees, 4-5 samples
// against short-falseness's 6 with one weak end). What short-falseness drops, a
// facet line or a noise fragment, has no unpaired right-angled edge at a known
// feature to start from, and noise's angles wobble rather than fall. A piece
// sharp to its end is IsLoneCrease's to judge. Only the first edge is the head,
// so no verdict hangs on a later edge's angle against kSmoothMaxDeg. Noisy
// ground is left to the edge count: there the one-ring pairing test reads
// a head split 1-to-4 otherwise than whole (crank.off's split kept 16
// halves more than its whole mesh does).
// O(length * valence).
inline constexpr double kFadeRiseDeg = 5.0;
bool IsLoneHead(const TriMesh& mesh, const Subcurve& s,
                const std::vector<double>& angle,
                const GrowingThresholds& growing,
                const std::vector<uint8_t>& known);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_LONE_CREASE_H_
