#include "core/curve_continuation.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/edge_strength.h"
#include "core/hub_index.h"
#include "core/straight_lines.h"

namespace ridgeline {
namespace {

// The turning angle at b of a-b-c, in [0, pi], and the unit binormal
// (zero when a-b-c is straight or degenerate).
struct Turn {
  double angle = 0;
  OpenMesh::Vec3d binormal{0, 0, 0};
};

Turn TurnAt(const TriMesh::Point& a, const TriMesh::Point& b,
            const TriMesh::Point& c) {
  Turn t;
  const OpenMesh::Vec3d d1 = b - a, d2 = c - b;
  const double n1 = d1.norm(), n2 = d2.norm();
  if (n1 == 0 || n2 == 0) return t;
  t.angle = std::acos(std::clamp(OpenMesh::dot(d1, d2) / (n1 * n2), -1.0, 1.0));
  const OpenMesh::Vec3d b3 = OpenMesh::cross(d1, d2);
  if (b3.norm() > 0) t.binormal = b3 / b3.norm();
  return t;
}

}  // namespace

bool TurnsSteadily(const TriMesh::Point& a, const TriMesh::Point& b,
                   const TriMesh::Point& c, const TriMesh::Point& d) {
  const Turn at_b = TurnAt(a, b, c), at_c = TurnAt(b, c, d);
  const double larger = std::max(at_b.angle, at_c.angle);
  const double tolerance =
      std::max(DegToRad(kSteadyTurnToleranceDeg), kSteadyTurnFraction * larger);
  if (std::fabs(at_b.angle - at_c.angle) > tolerance) return false;
  if (std::min(at_b.angle, at_c.angle) < DegToRad(kSteadyTurnToleranceDeg)) {
    return true;  // Straight on: no plane to keep.
  }
  return OpenMesh::dot(at_b.binormal, at_c.binormal) >=
         std::cos(DegToRad(kSteadyPlaneDeg));
}

CurveContinuation::CurveContinuation(const TriMesh& mesh,
                                     const std::vector<double>& angle,
                                     const GrowingThresholds& growing,
                                     const std::vector<uint8_t>* noisy_vertex,
                                     const CircleSteps* circles)
    : mesh_(mesh),
      angle_(angle),
      growing_(growing),
      noisy_vertex_(noisy_vertex),
      circles_(circles) {}

std::array<int, 2> CurveContinuation::Turned(int v, CurveBehind behind) const {
  // u: the first vertex behind v where the curve turns, else the arriving
  // edge's other end; t: the next one behind u where it turns, else the
  // farthest vertex seen on the straight run behind u; none when the curve
  // has not turned behind v.
  const auto p = [&](int x) { return mesh_.point(TriMesh::VertexHandle(x)); };
  int u = -1, t = -1, last = -1;
  int after = v;  // The vertex ahead of behind(i) along the curve.
  for (int i = 0; i < kContinuationHistory; ++i) {
    const int b = behind(i), before = behind(i + 1);
    if (b < 0) break;
    last = b;
    if (before < 0) break;  // The curve's start: no turn to read there.
    if (TurnAt(p(before), p(b), p(after)).angle >= kLineStraightRad) {
      if (u >= 0) {
        t = b;
        break;
      }
      u = b;
    }
    after = b;
  }
  // Straight behind (a lone seed, or its halves after a split): no turn
  // to keep.
  if (u < 0) return {behind(0), -1};
  if (t < 0 && last != u) t = last;
  return {u, t};
}

bool CurveContinuation::GoesOn(int u, int v, int w, double a) const {
  const auto wh = TriMesh::VertexHandle(w);
  if (HubIndex::IsHub(mesh_, wh)) return false;
  const auto p = [&](int x) { return mesh_.point(TriMesh::VertexHandle(x)); };
  for (auto h : mesh_.voh_range(wh)) {
    const int edge = mesh_.edge_handle(h).idx();
    if (!WithinFactor(angle_[edge], a, kContinuationAngleRatio)) continue;
    const int x = AlongLine(mesh_, angle_, w, edge);
    if (x == v || x == w || Noisy(x)) continue;
    if (TurnsSteadily(p(u), p(v), p(w), p(x))) return true;
  }
  return false;
}

std::optional<TriMesh::HalfedgeHandle> CurveContinuation::Next(
    TriMesh::HalfedgeHandle arriving, CurveBehind behind,
    absl::FunctionRef<bool(int vertex)> known_or_strong) const {
  if (circles_ != nullptr) {
    const int round = circles_->Next(arriving.idx());
    if (round >= 0) return TriMesh::HalfedgeHandle(round);
  }
  const auto vh = mesh_.to_vertex_handle(arriving);
  const int v = vh.idx();
  if (HubIndex::IsHub(mesh_, vh)) return std::nullopt;
  // Clean ground all round v: noise beside a crease bends its neighbours'
  // edges too.
  if (Noisy(v)) return std::nullopt;
  for (auto n : mesh_.vv_range(vh)) {
    if (Noisy(n.idx())) return std::nullopt;
  }
  const std::vector<EdgeCandidate> candidates =
      EdgeCandidates(mesh_, angle_, arriving);
  if (candidates.empty()) return std::nullopt;
  const EdgeCandidate* best = &candidates[0];
  for (const EdgeCandidate& c : candidates) {
    if (c.weighted > best->weighted ||
        (c.weighted == best->weighted &&
         mesh_.edge_handle(c.leaving).idx() <
             mesh_.edge_handle(best->leaving).idx())) {
      best = &c;
    }
  }
  const double a_e = angle_[mesh_.edge_handle(arriving).idx()];
  if (best->weighted < growing_.At(v).lower_rad ||
      !WithinFactor(best->face_angle, a_e, kContinuationAngleRatio)) {
    return std::nullopt;
  }
  const int w =
      AlongLine(mesh_, angle_, v, mesh_.edge_handle(best->leaving).idx());
  if (Noisy(w)) return std::nullopt;
  const std::array<int, 2> ut = Turned(v, behind);
  const auto p = [&](int x) { return mesh_.point(TriMesh::VertexHandle(x)); };
  const bool ahead = GoesOn(ut[0], v, w, best->face_angle);
  if (ut[1] < 0) {
    if (!ahead) return std::nullopt;
  } else if (!TurnsSteadily(p(ut[1]), p(ut[0]), p(v), p(w)) ||
             !(ahead || known_or_strong(w))) {
    return std::nullopt;
  }
  return best->leaving;
}

}  // namespace ridgeline
