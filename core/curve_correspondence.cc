#include "core/curve_correspondence.h"

#include <algorithm>
#include <cmath>

namespace ridgeline {
namespace {

// A link from a corner back to itself (a loop with one turn) has no two
// ends to match: it is parameterized as a loop.
bool IsLoopLike(const Polyline& line) {
  return line.closed ||
         (line.ids.size() > 2 && line.ids.front() == line.ids.back());
}

// Where vertex `vertex` at `position` lands on `line`, at its arc length s.
CurvePoint LandOn(const Polyline& line, double s, uint32_t vertex,
                  const Vec3& position) {
  const PolylinePoint at = PointAt(line, s, position);
  return CurvePoint{vertex, at.edge_from, at.edge_to, at.t, at.distance};
}

// x mod l, in [0, l).
double Wrap(double x, double l) { return std::fmod(std::fmod(x, l) + l, l); }

void CorrespondLoops(const Polyline& a, size_t na, const Polyline& b, size_t nb,
                     MatchedCurve& m) {
  const double la = a.length(), lb = b.length();
  const double start = Project(b, a.points[0]).arc_length;
  size_t quarter =
      std::lower_bound(a.arc.begin(), a.arc.end(), 0.25 * la) - a.arc.begin();
  quarter = std::min(quarter, na - 1);
  const double q = Project(b, a.points[quarter]).arc_length;
  const double ahead = std::fmod(q - start + 2 * lb, lb);
  m.reversed = ahead > 0.5 * lb;
  const double sign = m.reversed ? -1 : 1;
  for (size_t i = 0; i < na; ++i) {
    const double u = Wrap(start + sign * a.arc[i] / la * lb, lb);
    m.a_on_b.push_back(LandOn(b, u, a.ids[i], a.points[i]));
  }
  for (size_t j = 0; j < nb; ++j) {
    const double off = Wrap(sign * (b.arc[j] - start), lb);
    m.b_on_a.push_back(LandOn(a, off / lb * la, b.ids[j], b.points[j]));
  }
}

// The fraction of the way from `lo` to `hi` that x is, clamped to [0, 1]
// (0 when the span is empty or inverted).
double SpanFraction(double x, double lo, double hi) {
  return hi > lo ? std::clamp((x - lo) / (hi - lo), 0.0, 1.0) : 0.0;
}

void CorrespondLinks(const Polyline& a, size_t na, const Polyline& b, size_t nb,
                     MatchedCurve& m) {
  const double lb = b.length();
  const double front_on_b = Project(b, a.points.front()).arc_length;
  const double back_on_b = Project(b, a.points.back()).arc_length;
  m.reversed = front_on_b > back_on_b;
  // w: arc length along b in a's direction.
  auto to_w = [&](double u) { return m.reversed ? lb - u : u; };
  const double b0 = to_w(front_on_b), b1 = to_w(back_on_b);
  const Vec3& b_start = m.reversed ? b.points.back() : b.points.front();
  const Vec3& b_end = m.reversed ? b.points.front() : b.points.back();
  const double a0 = Project(a, b_start).arc_length;
  const double a1 = Project(a, b_end).arc_length;
  for (size_t i = 0; i < na; ++i) {
    const double w = b0 + SpanFraction(a.arc[i], a0, a1) * (b1 - b0);
    m.a_on_b.push_back(LandOn(b, to_w(w), a.ids[i], a.points[i]));
  }
  for (size_t j = 0; j < nb; ++j) {
    const double f = SpanFraction(to_w(b.arc[j]), b0, b1);
    m.b_on_a.push_back(LandOn(a, a0 + f * (a1 - a0), b.ids[j], b.points[j]));
  }
}

}  // namespace

MatchedCurve Correspond(const Polyline& a, const Polyline& b) {
  MatchedCurve m;
  m.length_a = a.length();
  m.length_b = b.length();
  const size_t na = a.vertex_count(), nb = b.vertex_count();
  if (a.points.size() < 2 || b.points.size() < 2) return m;
  if (IsLoopLike(a) && IsLoopLike(b)) {
    CorrespondLoops(a, na, b, nb, m);
  } else {
    // A loop against a link: cut the loop where the link begins.
    const Polyline a_open = a.closed ? CutLoopAt(a, b.points.front()) : a;
    const Polyline b_open = b.closed ? CutLoopAt(b, a_open.points.front()) : b;
    CorrespondLinks(a_open, na, b_open, nb, m);
  }
  return m;
}

}  // namespace ridgeline
