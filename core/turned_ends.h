#ifndef RIDGELINE_CORE_TURNED_ENDS_H_
#define RIDGELINE_CORE_TURNED_ENDS_H_

#include <cstdint>
#include <vector>

#include "core/curve_breaking.h"
#include "core/noisy_growing.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Turned ends (docs/DETECTOR.md, "Turned ends"; DetectOptions::Rules::
// turned_ends): a corner read from two long dropped pieces that meet there.
//
// The second look (second_look.h) takes a vertex for a corner where three
// grown curves end. On noisy ground a shallow chamfer ring's corners are
// where its sides meet its mitres, and the mitres (two edges, 25 degrees on
// an 18-degree chamfer) are what noise loses first. Then two curves end at
// each corner, every side of the ring has two weak ends, and an 8-edge side
// is short-false (below 2 x short_length_edges): the suite's noisy
// chamfer18_n8 lost its whole ring at 5 of the 8 tuned seeds though its
// sides' line averages read 14-23. Two pieces of short_length_edges or
// more meeting end to end and turning there by kTurnedEndMinDeg or more are
// two creases meeting at a corner, not noise: noise makes short pieces by
// the hundred, few long ones, and those few do not end at one vertex
// turning sharply. So such an end counts as a corner when
//  - it is noisy (GrowingThresholds::Noisy), or with clean turned ends
//    (below) on any ground, and two grown curves end there
//    (SecondLook::curve_ends), not one curve's own break;
//  - exactly two dropped pieces of short_length_edges or more, each with a
//    crisp edge (edge_contrast.h: the crease stands out from its
//    neighbours somewhere along it), end there (other pieces are not
//    counted), sharing no other vertex. Without the crisp edge spot.obj (a
//    smooth model, coarse enough that local noise reads it noisy) took 16
//    false edges: two 8-edge pieces of its soft folds meeting at 125
//    degrees, neither with a crisp edge;
//  - their first edges from the vertex make kTurnedEndMaxOpenDeg or less
//    (a turn of 45 degrees or more: a crease noise cut in its middle goes
//    on straight and is the gap step's, second_look.h).
//
// Clean turned ends (DetectOptions::Rules::clean_turned_ends): clean
// ground keeps a corner's three curves only when its third crease grows.
// Where that crease is one shallow edge that no rule seeds (a coarse
// export's 34-38-degree line where an oil groove meets a washer's face,
// tests/data/cad_holdout13's thrust washer), the chamfer circle's arcs
// between the grooves (8 edges, 28-31 degrees, crisp) and the groove's
// chamfer curves (7 edges) end two by two at the groove's corners and are
// short-false with two weak ends. Two long crisp pieces meeting end to
// end at a turn of 45 degrees or more are two creases meeting at a corner
// on clean ground too: a facet line is no crisp crease, and a crease's own
// break goes on straight.
inline constexpr double kTurnedEndMaxOpenDeg = 135.0;

// Flags by vertex (empty when none): the turned ends of `dropped` (the
// pieces dropped as short), where `curve_ends` counts the grown curves
// ending at each vertex, `growing` says which vertices are noisy and
// `crisp` (by edge) flags the crisp edges; with `clean`
// (DetectOptions::Rules::clean_turned_ends) the ends need not be noisy.
// O(dropped pieces log dropped pieces).
std::vector<uint8_t> FindTurnedEnds(const TriMesh& mesh,
                                    const std::vector<Subcurve>& dropped,
                                    const std::vector<uint8_t>& curve_ends,
                                    const GrowingThresholds& growing,
                                    int short_length_edges,
                                    const std::vector<uint8_t>& crisp,
                                    bool clean = false);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TURNED_ENDS_H_
