#ifndef RIDGELINE_CORE_BEND_SIGN_H_
#define RIDGELINE_CORE_BEND_SIGN_H_

namespace ridgeline {

// Bends below this (radians, or the sine of the angle: the same at this
// size) have no sign. A plane of a CAD part given to six digits is flat to
// the last bit where it lies along an axis, and rotated, or moved 1e5 away
// in double, it bends by 1e-11 to 1e-8 either way at random: a convexity
// read from that sign (a pair of like creases, a line's signed mean) made
// crank.off's rotated copy lose 1.2% of its feature edges. 1e-6 is far
// below any bend a stage judges (the smallest, local noise's flat, is half
// a degree).
inline constexpr double kSignlessBendRad = 1e-6;

// +1 convex, -1 concave, 0 flat: the sign of `bend`, an angle or the sine
// of one, signed convex-positive; 0 within kSignlessBendRad of zero.
inline int BendSign(double bend) {
  return bend > kSignlessBendRad ? 1 : (bend < -kSignlessBendRad ? -1 : 0);
}

// The same for the height of a face's far vertex over the plane of the
// face across the edge (negative: below it, convex) at `distance` from
// the edge's end: its sine is height / distance.
inline int HeightBendSign(double height, double distance) {
  return BendSign(-height / (distance > 0 ? distance : 1.0));
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_BEND_SIGN_H_
