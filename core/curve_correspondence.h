#ifndef RIDGELINE_CORE_CURVE_CORRESPONDENCE_H_
#define RIDGELINE_CORE_CURVE_CORRESPONDENCE_H_

#include "core/feature_matching.h"
#include "core/polyline.h"

namespace ridgeline {

// The correspondence of two matched curves, a and b (see MatchedCurve): by
// arc length between matched ends, the direction taken from the curves'
// shape.
//  - Two loops (or links from a corner back to itself) start where a's
//    first vertex projects onto b; the direction is where a quarter of the
//    way along a lands on b.
//  - A loop against a link is first cut open where the link begins.
//  - Two links run between the projections of each one's ends onto the
//    other; a vertex past the other's end maps to that end.
// Fills reversed, length_a, length_b, a_on_b and b_on_a of the result (left
// empty when either has fewer than two points); curve_a, curve_b and
// distance are the caller's. O((na + nb) log(na + nb)).
MatchedCurve Correspond(const Polyline& a, const Polyline& b);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CURVE_CORRESPONDENCE_H_
