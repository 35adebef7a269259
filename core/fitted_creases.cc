#include "core/fitted_creases.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "core/angles.h"
#include "core/falseness.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;

// Vertices at most: both ends and their neighbours, valence capped.
constexpr int kMaxPoints = 2 * kFitMaxValence + 2;

Vec3 Point(const TriMesh& mesh, int v) {
  return mesh.point(TriMesh::VertexHandle(v));
}

// The neighbour of `v` (not `from`) that continues the direction from
// `from` to `v` most nearly straight: the edge's line going on. -1 when
// `v` has more than kFitMaxValence edges.
int GoingOn(const TriMesh& mesh, int from, int v) {
  const Vec3 d = (Point(mesh, v) - Point(mesh, from)).normalized();
  int best = -1, valence = 0;
  double best_cos = -2;
  for (auto w : mesh.vv_range(TriMesh::VertexHandle(v))) {
    if (++valence > kFitMaxValence) return -1;
    if (w.idx() == from) continue;
    const double c = OpenMesh::dot(
        d, (mesh.point(w) - mesh.point(TriMesh::VertexHandle(v))).normalized());
    if (c > best_cos) best_cos = c, best = w.idx();
  }
  return best;
}

// One side's points in the edge's frame.
struct Side {
  std::array<std::array<double, 3>, kMaxPoints> p;  // tau, s, h.
  int count = 0;
  void Add(double tau, double s, double h) {
    if (count < kMaxPoints) p[count++] = {tau, s, h};
  }
};

struct SideFit {
  double slope = 0;     // alpha: dh / ds at the edge.
  double residual = 0;  // RMS, in the frame's units.
};

// Solves the 4 x 4 system a x = b in place (Gaussian elimination with
// partial pivoting); false when singular.
bool Solve4(double a[4][4], double b[4]) {
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r) {
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
    }
    if (!(std::fabs(a[pivot][c]) > 0)) return false;
    std::swap(a[c], a[pivot]);
    std::swap(b[c], b[pivot]);
    for (int r = c + 1; r < 4; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int k = c; k < 4; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int c = 3; c >= 0; --c) {
    for (int k = c + 1; k < 4; ++k) b[c] -= a[c][k] * b[k];
    b[c] /= a[c][c];
  }
  return true;
}

// h = alpha s + beta s^2 + gamma (tau^2 - L^2 / 4) + delta s tau by least
// squares, the last three damped by kFitRidge L^4.
SideFit FitSide(const Side& side, double length) {
  double a[4][4] = {}, b[4] = {};
  const double quarter = length * length / 4;
  auto row = [&](const std::array<double, 3>& q, double out[4]) {
    out[0] = q[1];
    out[1] = q[1] * q[1];
    out[2] = q[0] * q[0] - quarter;
    out[3] = q[1] * q[0];
  };
  for (int i = 0; i < side.count; ++i) {
    double x[4];
    row(side.p[i], x);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) a[r][c] += x[r] * x[c];
      b[r] += x[r] * side.p[i][2];
    }
  }
  const double ridge = kFitRidge * quarter * quarter * 16;
  for (int r = 1; r < 4; ++r) a[r][r] += ridge;
  SideFit fit;
  double coef[4] = {b[0], b[1], b[2], b[3]};
  if (!Solve4(a, coef)) return fit;
  fit.slope = coef[0];
  double sum = 0;
  for (int i = 0; i < side.count; ++i) {
    double x[4];
    row(side.p[i], x);
    const double r = side.p[i][2] - (coef[0] * x[0] + coef[1] * x[1] +
                                     coef[2] * x[2] + coef[3] * x[3]);
    sum += r * r;
  }
  fit.residual = std::sqrt(sum / side.count);
  return fit;
}

// The far corner of the face of halfedge `h`.
int FarCorner(const TriMesh& mesh, TriMesh::HalfedgeHandle h) {
  return mesh.to_vertex_handle(mesh.next_halfedge_handle(h)).idx();
}

}  // namespace

SidesFit FitSides(const TriMesh& mesh, const MeshMeasures& m, int edge) {
  SidesFit out;
  const auto h0 = mesh.halfedge_handle(TriMesh::EdgeHandle(edge), 0);
  const auto h1 = mesh.opposite_halfedge_handle(h0);
  if (mesh.is_boundary(h0) || mesh.is_boundary(h1)) return out;
  const int a = mesh.from_vertex_handle(h0).idx();
  const int b = mesh.to_vertex_handle(h0).idx();
  const int a_on = GoingOn(mesh, b, a), b_on = GoingOn(mesh, a, b);
  if (a_on < 0 || b_on < 0) return out;
  const Vec3 pa = Point(mesh, a), pb = Point(mesh, b);
  const double length = (pb - pa).norm();
  if (!(length > 0)) return out;
  const Vec3 t = (pb - pa) / length, mid = (pa + pb) * 0.5;
  Vec3 n = m.face_normal[mesh.face_handle(h0).idx()] +
           m.face_normal[mesh.face_handle(h1).idx()];
  if (!(n.norm() > 0)) return out;
  n.normalize();
  Vec3 across = OpenMesh::cross(t, n);
  if (OpenMesh::dot(Point(mesh, FarCorner(mesh, h0)) - mid, across) < 0) {
    across = -across;
  }
  out.end_dip = M_PI / 2;
  for (int i = 0; i < 2; ++i) {
    const int end = i == 0 ? a : b, on = i == 0 ? a_on : b_on;
    const Vec3 d = Point(mesh, on) - Point(mesh, end);
    const double dist = d.norm();
    out.dip[i] =
        dist > 0
            ? std::asin(std::min(1.0, std::fabs(OpenMesh::dot(d, n)) / dist))
            : 0;
    out.end_dip = std::min(out.end_dip, out.dip[i]);
    out.on_edge[i] =
        mesh.edge_handle(mesh.find_halfedge(TriMesh::VertexHandle(end),
                                            TriMesh::VertexHandle(on)))
            .idx();
  }
  Side sides[2];
  int seen[kMaxPoints], n_seen = 0;
  auto add = [&](int v, bool both) {
    if (std::find(seen, seen + n_seen, v) != seen + n_seen) return;
    if (n_seen < kMaxPoints) seen[n_seen++] = v;
    const Vec3 d = Point(mesh, v) - mid;
    const double tau = OpenMesh::dot(d, t), s = OpenMesh::dot(d, across);
    const double h = OpenMesh::dot(d, n);
    if (both || s > 0) sides[0].Add(tau, s, h);
    if (both || s <= 0) sides[1].Add(tau, s, h);
  };
  seen[n_seen++] = a;
  seen[n_seen++] = b;
  add(a_on, true);
  add(b_on, true);
  for (int end : {a, b}) {
    for (auto w : mesh.vv_range(TriMesh::VertexHandle(end)))
      add(w.idx(), false);
  }
  if (sides[0].count < 4 || sides[1].count < 4) return out;
  const SideFit one = FitSide(sides[0], length);
  const SideFit two = FitSide(sides[1], length);
  out.valid = true;
  out.fold = std::fabs(std::atan(two.slope) - std::atan(one.slope));
  out.residual = std::max(one.residual, two.residual) / length;
  out.points = std::min(sides[0].count, sides[1].count);
  return out;
}

bool FitsAsCrease(const TriMesh& mesh, const MeshMeasures& m, int edge) {
  const double a = m.face_angle[edge];
  const double min_rad = DegToRad(kFitMinDeg);
  if (a < min_rad || a >= M_PI) return false;
  const SidesFit fit = FitSides(mesh, m, edge);
  return fit.valid && fit.residual <= kFitMaxResidual && fit.fold >= min_rad &&
         fit.fold >= kFitLowRatio * a && fit.fold <= kFitHighRatio * a;
}

bool FittedAlong(const TriMesh& mesh, const MeshMeasures& m,
                 const std::vector<int>& edges) {
  if (edges.empty()) return false;
  size_t fitted = 0;
  for (int e : edges) {
    fitted += m.face_angle[e] >= DegToRad(kUniformCreaseDeg) ||
              FitsAsCrease(mesh, m, e);
  }
  return fitted >= kFitCurveShare * edges.size();
}

}  // namespace ridgeline
