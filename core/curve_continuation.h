#ifndef RIDGELINE_CORE_CURVE_CONTINUATION_H_
#define RIDGELINE_CORE_CURVE_CONTINUATION_H_

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "absl/functional/function_ref.h"
#include "core/noisy_growing.h"
#include "core/tri_mesh.h"
#include "core/uniform_circles.h"

namespace ridgeline {

// Curve continuation (docs/DETECTOR.md, "Curve continuation";
// DetectOptions::Rules::curve_continuation), which the paper does not
// have: where a curve's url-strongest edge is none, it goes on into the
// edge that continues its own shape.
//
// CAD meshers put a chamfer or countersink between two circles of
// vertices offset in angle, so the strip between them is cut by
// diagonals that bend (10-13 degrees on a 45-degree chamfer read 37-40)
// and run nearly along the circles. The paper's ratio test then stops the
// circle (39.3 against 4 x 11.1), and below theta_u no fallback takes it
// on: the circle comes out in pieces, short-false. What the circle has and
// the diagonals have not is its shape: a CAD circle is cut into equal
// chords, so it turns by the same angle in the same plane at every vertex
// (a straight crease by none), while a diagonal leaves that plane, crosses
// to the other circle and the next diagonal turns back (a zig-zag).
//
// At a clean vertex v (not LocalNoise's noisy_vertex, nor the far ends
// looked at; no hub) where the curve
// arrives by e, the candidate g with the largest weighted angle is taken
// when: w(g, e) >= theta_l; A(g) and A(e) are within kContinuationAngleRatio
// of each other; and the path through g turns steadily (TurnsSteadily):
// - behind: the curve's two vertices before v and g's far end, when the
//   curve has turned before (else, a straight line or a lone seed, nothing
//   is asked behind);
// - ahead: from g's far end w, some edge of about g's angle goes on
//   steadily, or w is a known feature or strong in angle defect (the last
//   chord of an arc ending at a corner).
// A lone seed with nothing behind needs the path ahead. The paper's
// A(g) >= B(g, e) is not asked: a coarse circle of a shallow chamfer turns
// by more than its face angle (a 13-gon turns 27.7 degrees; the hex nut's
// 30-degree chamfer reads 19-27), and the steady turning says more.
// Points are taken past line points (straight_lines.h), so a 1-to-4 split
// sees the same chords. `angle` is the crease angle by edge index.
// O(valence^2) at v, only where the url rules found nothing.
inline constexpr double kContinuationAngleRatio = 1.5;
// Two turns are equal within max(kSteadyTurnToleranceDeg,
// kSteadyTurnFraction x the larger); below kSteadyTurnToleranceDeg a turn
// has no plane, above it the two turns' planes (their binormals) agree
// within kSteadyPlaneDeg. Tight: a CAD circle's chords are equal to float
// precision, while noise beside a crease turns it by a few degrees either
// way (half-noisy fixtures, casting.off split 1-to-4).
inline constexpr double kSteadyTurnToleranceDeg = 1.0;
inline constexpr double kSteadyTurnFraction = 0.1;
inline constexpr double kSteadyPlaneDeg = 15.0;
// How far back along the curve its last turns are looked for.
inline constexpr int kContinuationHistory = 64;

// True when the polyline a-b-c-d turns at c as it turned at b.
bool TurnsSteadily(const TriMesh::Point& a, const TriMesh::Point& b,
                   const TriMesh::Point& c, const TriMesh::Point& d);

// The curve's vertices behind the vertex it arrives at: behind(0) is the
// arriving edge's other end, behind(i) the one before behind(i - 1); -1
// past the curve's start.
using CurveBehind = absl::FunctionRef<int(int i)>;

class CurveContinuation {
 public:
  // `growing` gives theta_l by vertex; `noisy_vertex` (LocalNoise; null:
  // clean ground everywhere) says where the rule does not apply; `circles`
  // (uniform_circles.h; null: none) are taken round first, wherever they
  // are: each of their steps was judged by the walk that found them. All
  // must outlive it.
  CurveContinuation(const TriMesh& mesh, const std::vector<double>& angle,
                    const GrowingThresholds& growing,
                    const std::vector<uint8_t>* noisy_vertex,
                    const CircleSteps* circles = nullptr);

  // The continuation at the to-vertex of `arriving` as above, or none.
  std::optional<TriMesh::HalfedgeHandle> Next(
      TriMesh::HalfedgeHandle arriving, CurveBehind behind,
      absl::FunctionRef<bool(int vertex)> known_or_strong) const;

 private:
  // The two vertices where the curve last turned behind v (past straight
  // runs), or -1.
  std::array<int, 2> Turned(int v, CurveBehind behind) const;
  // True when some edge at w of about `a` goes on steadily from u-v-w.
  bool GoesOn(int u, int v, int w, double a) const;
  bool Noisy(int v) const {
    return noisy_vertex_ != nullptr && (*noisy_vertex_)[v] != 0;
  }

  const TriMesh& mesh_;
  const std::vector<double>& angle_;
  const GrowingThresholds& growing_;
  const std::vector<uint8_t>* noisy_vertex_;
  const CircleSteps* circles_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_CURVE_CONTINUATION_H_
